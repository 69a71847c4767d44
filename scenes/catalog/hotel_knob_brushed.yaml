# doorsim scene: dark hotel room door with card reader
name: hotel_knob_brushed
family: hotel_room
description: dark hotel room door with card reader
wall:
  color: [0.75, 0.68, 0.58]
door:
  width: 0.9
  color: [0.35, 0.25, 0.2]
  hinge_side: right
frame:
  width: 0.08
  depth: 0.018
  color: [0.3, 0.22, 0.18]
fixtures:
- {kind: knob, material: brushed}
- {kind: deadbolt_thumbturn, height: 1.18}
