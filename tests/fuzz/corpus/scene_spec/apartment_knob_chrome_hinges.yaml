# doorsim scene: white apartment entrance door with deadbolt
name: apartment_knob_chrome_hinges
family: apartment
description: white apartment entrance door with deadbolt
wall:
  color: [0.8, 0.76, 0.7]
door:
  width: 0.9
  color: [0.9, 0.9, 0.86]
  hinge_side: left
frame:
  width: 0.07
  depth: 0.015
  color: [0.95, 0.95, 0.93]
fixtures:
- {kind: knob, material: chrome}
- {kind: hinge, material: chrome, height: 0.25}
- {kind: hinge, material: chrome, height: 1.0}
- {kind: hinge, material: chrome, height: 1.8}
- {kind: door_stop, mount: door, height: 0.12, backset: 0.2}
