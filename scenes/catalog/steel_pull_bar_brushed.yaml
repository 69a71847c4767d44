# doorsim scene: grey steel fire door, 1.0 m, slim steel frame
name: steel_pull_bar_brushed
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
- {kind: pull_bar, material: brushed}
- {kind: push_plate, height: 1.25, backset: 0.12}
- {kind: kick_plate}
