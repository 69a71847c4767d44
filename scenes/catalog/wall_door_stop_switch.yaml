# doorsim scene: wall-mounted door stop at handle height
name: wall_door_stop_switch
family: corridor_wall
description: wall-mounted door stop at handle height
wall:
  color: [0.86, 0.85, 0.8]
fixtures:
- {kind: door_stop, mount: wall, y: 0.1, height: 0.95}
- {kind: light_switch, mount: wall, y: -0.3, height: 1.1}
