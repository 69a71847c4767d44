# doorsim scene: white apartment entrance door with deadbolt
name: apartment_knob_deadbolt
family: apartment
description: white apartment entrance door with deadbolt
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
- {kind: knob, material: brushed}
- {kind: deadbolt_thumbturn, height: 1.18}
- {kind: key_cylinder, height: 1.3}
