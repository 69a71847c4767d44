# doorsim scene: hinges, a door stop and a coat hook, no handle
name: office_hinges_stop_hook
family: white_office
description: hinges, a door stop and a coat hook, no handle
wall:
  color: [0.7, 0.72, 0.74]
door:
  width: 0.9
  color: [0.93, 0.93, 0.9]
  hinge_side: right
frame:
  width: 0.09
  depth: 0.02
  color: [0.9, 0.9, 0.9]
fixtures:
- {kind: hinge, material: brushed, height: 0.25}
- {kind: hinge, material: brushed, height: 1.0}
- {kind: hinge, material: brushed, height: 1.8}
- {kind: door_stop, mount: door, height: 0.95, backset: 0.25}
- {kind: coat_hook, height: 1.0, backset: 0.4}
