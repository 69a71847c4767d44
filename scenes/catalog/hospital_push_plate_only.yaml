# doorsim scene: push door: push plate and kick plate, no handle
name: hospital_push_plate_only
family: hospital
description: 'push door: push plate and kick plate, no handle'
wall:
  color: [0.93, 0.93, 0.9]
door:
  width: 1.0
  color: [0.7, 0.82, 0.72]
  hinge_side: left
  thickness: 0.045
frame:
  width: 0.06
  depth: 0.015
  color: [0.85, 0.88, 0.85]
fixtures:
- {kind: push_plate, height: 1.0, backset: 0.1}
- {kind: kick_plate}
