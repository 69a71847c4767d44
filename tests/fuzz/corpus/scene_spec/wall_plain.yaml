# doorsim scene: plain wall, nothing on it
name: wall_plain
family: corridor_wall
description: plain wall, nothing on it
wall:
  color: [0.86, 0.85, 0.8]
