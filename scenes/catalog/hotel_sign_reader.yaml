# doorsim scene: hotel door: sign, deadbolt and card reader at handle height
name: hotel_sign_reader
family: hotel_room
description: 'hotel door: sign, deadbolt and card reader at handle height'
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
- {kind: sign, height: 1.0, width: 0.15, backset: 0.15}
- {kind: card_reader, mount: wall, y: -0.613, height: 1.0}
- {kind: deadbolt_thumbturn, height: 1.0}
