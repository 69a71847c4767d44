# doorsim scene: blue painted classroom door, 0.95 m
name: classroom_knob_brushed
family: blue_classroom
description: blue painted classroom door, 0.95 m
wall:
  color: [0.9, 0.88, 0.8]
door:
  width: 0.95
  color: [0.2, 0.35, 0.65]
  hinge_side: right
frame:
  width: 0.06
  depth: 0.012
  color: [0.2, 0.3, 0.55]
fixtures:
- {kind: knob, material: brushed, knob_diameter: 0.06}
