# doorsim scene: white apartment entrance door with deadbolt
name: apartment_lever_painted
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
- kind: lever
  material: painted
  color: [0.95, 0.95, 0.95]
- {kind: coat_hook, height: 1.7, backset: 0.45}
