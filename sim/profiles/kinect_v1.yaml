# Microsoft Kinect v1 (the PrimeSense design the Xtion shares): the same baseline, disparity
# resolution and noise model; the Kinect's rated range starts at 0.8 m and its drivers return from
# about 0.5 m; its noise figures are the ones Nguyen et al. (2012) measured on a Kinect. Sources as
# in xtion.yaml. The Kinect's focal length (about 580 px) comes from the camera intrinsics.
name: kinect_v1
range: {enabled: true, min_m: 0.5, max_m: 4.0}
projector_shadow: {enabled: true, baseline_m: 0.075}
specular:
  enabled: true
  chrome_cone_deg: 5.0
  brushed_dropout_head_on: 0.05
  brushed_dropout_grazing: 0.9
grazing: {enabled: true, max_angle_deg: 80.0}
thin: {enabled: true, min_size_px: 2}
axial_noise: {enabled: true, a_m: 0.0012, b_per_m: 0.0019, z0_m: 0.4, grazing_term_m: 0.0001, grazing_from_deg: 60.0}
lateral_noise: {enabled: true, sigma0_px: 0.8, slope_px: 0.035, edge_jump_m: 0.02}
quantization: {enabled: true, subpixel: 8}
