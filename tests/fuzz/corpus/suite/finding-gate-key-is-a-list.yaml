scenarios:
  - scene: oak_lever_matte
    gates: {by_kind: {[a, b]: {min_recall: 1}}}
