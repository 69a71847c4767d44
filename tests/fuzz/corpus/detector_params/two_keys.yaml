voxel_m: 0.004
detect_specular: false
