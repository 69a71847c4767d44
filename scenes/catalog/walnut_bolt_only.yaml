# doorsim scene: chrome deadbolt and key cylinder at handle height, no handle
name: walnut_bolt_only
family: dark_walnut
description: chrome deadbolt and key cylinder at handle height, no handle
wall:
  color: [0.85, 0.82, 0.75]
door:
  width: 0.85
  color: [0.3, 0.2, 0.12]
  hinge_side: left
frame:
  width: 0.08
  depth: 0.02
  color: [0.28, 0.18, 0.1]
fixtures:
- {kind: deadbolt_thumbturn, height: 0.95, material: chrome}
- {kind: key_cylinder, height: 1.1, material: chrome}
