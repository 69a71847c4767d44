# doorsim scene: steel push door: plates and sign only
name: steel_plates_only
family: grey_steel
description: 'steel push door: plates and sign only'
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
- {kind: kick_plate}
- {kind: push_plate, height: 1.0, backset: 0.15}
- {kind: sign, height: 1.5}
