# doorsim scene: narrow 0.75 m pine door, no casing
name: pine_knob_matte
family: narrow_pine
description: narrow 0.75 m pine door, no casing
wall:
  color: [0.92, 0.9, 0.85]
door:
  width: 0.75
  color: [0.82, 0.66, 0.45]
  hinge_side: right
  thickness: 0.035
frame: {width: 0.0}
fixtures:
- kind: knob
  material: matte
  color: [0.2, 0.12, 0.06]
