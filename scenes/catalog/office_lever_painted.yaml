# doorsim scene: white painted office door, grey wall, wide casing
name: office_lever_painted
family: white_office
description: white painted office door, grey wall, wide casing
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
- kind: lever
  material: painted
  color: [0.15, 0.15, 0.15]
- {kind: card_reader, mount: wall, y: -0.623}
