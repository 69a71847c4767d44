scenes: [[x]]
splits: {train: [oak_panel]}
