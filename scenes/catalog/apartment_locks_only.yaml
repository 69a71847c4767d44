# doorsim scene: deadbolt and key cylinder at handle height, no handle (the thesis false positive)
name: apartment_locks_only
family: apartment
description: deadbolt and key cylinder at handle height, no handle (the thesis false positive)
wall:
  color: [0.8, 0.76, 0.7]
door:
  width: 0.9
  color: [0.9, 0.9, 0.86]
  hinge_side: left
frame:
  width: 0.07
  depth: 0.015
  color: [0.95, 0.95, 0.93]
fixtures:
- {kind: deadbolt_thumbturn, height: 0.98}
- {kind: key_cylinder, height: 1.15}
