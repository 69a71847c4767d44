# doorsim scene: card reader and switch at handle height
name: wall_card_reader
family: corridor_wall
description: card reader and switch at handle height
wall:
  color: [0.86, 0.85, 0.8]
fixtures:
- {kind: card_reader, mount: wall, y: 0.0, height: 1.0}
- {kind: light_switch, mount: wall, y: 0.25, height: 1.0}
