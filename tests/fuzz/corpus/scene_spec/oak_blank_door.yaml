# doorsim scene: door with nothing on it
name: oak_blank_door
family: oak_panel
description: door with nothing on it
wall:
  color: [0.88, 0.86, 0.78]
door:
  width: 0.9
  color: [0.55, 0.38, 0.22]
  hinge_side: left
frame:
  width: 0.07
  depth: 0.015
  color: [0.95, 0.95, 0.93]
