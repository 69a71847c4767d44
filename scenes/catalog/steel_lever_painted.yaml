# doorsim scene: grey steel fire door, 1.0 m, slim steel frame
name: steel_lever_painted
family: grey_steel
description: grey steel fire door, 1.0 m, slim steel frame
wall:
  color: [0.8, 0.8, 0.78]
door:
  width: 1.0
  thickness: 0.05
  recess: 0.01
  color: [0.55, 0.57, 0.6]
  hinge_side: left
frame:
  width: 0.05
  depth: 0.01
  color: [0.5, 0.52, 0.55]
fixtures:
- kind: lever
  material: painted
  color: [0.1, 0.1, 0.1]
- {kind: key_cylinder, height: 0.88}
