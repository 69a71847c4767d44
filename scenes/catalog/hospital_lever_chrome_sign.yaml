# doorsim scene: pale green hospital door, 1.0 m, stainless hardware
name: hospital_lever_chrome_sign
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
- {kind: lever, material: chrome}
- {kind: sign, height: 1.5, width: 0.3}
