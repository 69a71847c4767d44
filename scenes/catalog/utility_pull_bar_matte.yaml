# doorsim scene: olive utility-room door, 0.8 m, painted steel frame
name: utility_pull_bar_matte
family: utility
description: olive utility-room door, 0.8 m, painted steel frame
wall:
  color: [0.7, 0.7, 0.68]
door:
  width: 0.8
  color: [0.45, 0.5, 0.42]
  hinge_side: left
  thickness: 0.045
frame:
  width: 0.05
  depth: 0.01
  color: [0.4, 0.42, 0.4]
fixtures:
- kind: pull_bar
  material: matte
  color: [0.1, 0.1, 0.1]
