# doorsim scene: dark walnut door, 0.85 m, dark casing
name: walnut_knob_chrome
family: dark_walnut
description: dark walnut door, 0.85 m, dark casing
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
- {kind: knob, material: chrome}
- {kind: deadbolt_thumbturn, material: chrome}
