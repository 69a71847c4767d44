# doorsim scene: a row of coat hooks at handle height
name: wall_coat_hooks
family: corridor_wall
description: a row of coat hooks at handle height
wall:
  color: [0.86, 0.85, 0.8]
fixtures:
- {kind: coat_hook, mount: wall, y: -0.3, height: 1.0}
- {kind: coat_hook, mount: wall, y: 0.0, height: 1.0}
- {kind: coat_hook, mount: wall, y: 0.3, height: 1.0}
