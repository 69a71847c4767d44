# doorsim scene: oak panel door in a cream wall, white casing
name: oak_lever_matte
family: oak_panel
description: oak panel door in a cream wall, white casing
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
fixtures:
- {kind: lever, material: matte, height: 1.02}
- {kind: light_switch, mount: wall, y: 0.623}
