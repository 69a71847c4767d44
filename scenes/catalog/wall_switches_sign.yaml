# doorsim scene: wall with two light switches and a sign at handle height
name: wall_switches_sign
family: corridor_wall
description: wall with two light switches and a sign at handle height
wall:
  color: [0.86, 0.85, 0.8]
fixtures:
- {kind: light_switch, mount: wall, y: 0.3, height: 1.05}
- {kind: light_switch, mount: wall, y: 0.42, height: 1.05}
- {kind: sign, mount: wall, y: -0.2, height: 1.0, width: 0.3}
