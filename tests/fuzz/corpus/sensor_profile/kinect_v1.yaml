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
# Spatially correlated axial noise (issue 18). A structured-light sensor computes disparity by
# matching a correlation window (9x7 or 9x9 px on the PrimeSense chip: Konolige & Mihelich,
# "Technical description of Kinect calibration", ROS wiki kinect_calibration/technical), so
# neighbouring pixels share their error. The window is fixed in pixels, so the correlation is in
# pixels whatever the depth (in metres it grows with z). Model: white normals per pixel from the
# seed hash, filtered by a first-order recursive filter y[n] = a y[n-1] + x[n] run `passes` times
# (alternating direction) along rows and along columns, normalized to unit variance, then scaled
# per pixel by the sigma_z above (which it replaces as the noise's shape, not its size).
# Targets: measured on the real Kinect frame tests/data/real-kinect/floor_laptop_box.pcd, floor
# box u 20-120, v 60-140 (1.27 m mean depth, 60 deg incidence), plane fitted in inverse depth,
# depth residual, normalized autocorrelation (`doorsim sensor-compare`, sim/plane_patch.h).
# Poles and passes: fitted so that the *rendered* wall at 1.3 m, quantization included, matches
# the targets (sensor-check): quantization adds a nearly white part, so the field itself is
# smoother than the targets (field alone, lag 1: 0.95 rows, 0.88 columns).
correlated_noise:
  enabled: true
  row_pole: 0.60      # along a row (u); rows are more correlated than columns, as measured
  row_passes: 3
  col_pole: 0.60      # along a column (v)
  col_passes: 2
  target_lags_px: [1, 2, 3, 5, 8]
  target_rows: [0.82, 0.65, 0.53, 0.31, 0.08]   # real Kinect, measured (see above)
  target_cols: [0.67, 0.49, 0.33, 0.15, 0.10]
# Low-albedo surfaces (Material dark: black matte paint, dark rubber). The pattern's signal on a
# Lambertian surface lit by the projector is proportional to albedo * cos(theta) / z^2 (z in m);
# below min_signal there is no return (fraying between 0.5 and 1.5 x min_signal). albedo 0.05:
# near-infrared reflectance of carbon-black paint, about 5% at 800-900 nm (Levinson, Berdahl &
# Akbari 2005, solar spectral properties of pigments). min_signal: chosen, not measured, so that a
# black surface returns to about 2 m head-on and to about 60 deg at 1.5 m (dark objects vanish
# at distance and obliquely, as users of Kinect-class sensors report); calibrate it on a dark
# patch with `doorsim sensor-compare`. The other materials are bright enough that the signal never
# limits them inside the range and grazing limits, so they are not tested against it.
dark: {enabled: true, albedo: 0.05, min_signal: 0.0125}
