# doorsim scene: pale green hospital door, 1.0 m, stainless hardware
name: hospital_lever_kick_plate
family: hospital
description: pale green hospital door, 1.0 m, stainless hardware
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
- {kind: lever, material: brushed, length: 0.15}
- {kind: kick_plate}
- {kind: push_plate, height: 1.3, backset: 0.1}
