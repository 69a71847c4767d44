seed: 1
splits:
  train: [{a: 1}]
