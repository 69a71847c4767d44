# doorsim scene: oak door ajar by 20 degrees
name: oak_ajar_lever
family: oak_panel
description: oak door ajar by 20 degrees
wall:
  color: [0.88, 0.86, 0.78]
door:
  width: 0.9
  color: [0.55, 0.38, 0.22]
  hinge_side: left
  ajar_deg: 20
frame:
  width: 0.07
  depth: 0.015
  color: [0.95, 0.95, 0.93]
fixtures:
- {kind: lever, material: brushed}
