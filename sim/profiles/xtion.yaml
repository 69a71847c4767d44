# Asus Xtion Pro Live (the thesis's sensor): structured light, PrimeSense reference design.
# Every effect can be switched off with `enabled: false`. Sources:
#  - range: rated 0.8-3.5 m; OpenNI drivers return from about 0.5 m (Asus datasheet, OpenNI).
#  - baseline: IR projector-camera baseline about 7.5 cm (PrimeSense reference design, as Kinect v1).
#  - disparity resolved to 1/8 pixel; depth step dz = z^2 / (8 f b) (Khoshelham & Elberink 2012).
#  - axial noise sigma_z(z, theta) = 0.0012 + 0.0019 (z - 0.4)^2 m, plus 0.0001/sqrt(z) *
#    theta^2 / (pi/2 - theta)^2 beyond 60 deg (Nguyen, Izadi, Lovell 2012); lateral noise
#    sigma_L(theta) = 0.8 + 0.035 theta / (pi/2 - theta) px at depth edges (same paper).
#  - specular, grazing and thin-structure dropouts: qualitative behaviour of structured light
#    (chrome returns nothing except near the mirror direction; grazing surfaces and parts
#    thinner than about two pixels vanish); the cone and probabilities are chosen to reproduce
#    the thesis's figures 5.2 and 5.7, not measured.
name: xtion
range: {enabled: true, min_m: 0.5, max_m: 3.5}
projector_shadow: {enabled: true, baseline_m: 0.075}
specular:
  enabled: true
  chrome_cone_deg: 5.0            # chrome returns only where the normal is this close to the ray
  brushed_dropout_head_on: 0.05   # brushed metal: dropout probability seen head-on ...
  brushed_dropout_grazing: 0.9    # ... growing quadratically with the angle to this at 90 deg
grazing: {enabled: true, max_angle_deg: 80.0}
thin: {enabled: true, min_size_px: 2}
axial_noise: {enabled: true, a_m: 0.0012, b_per_m: 0.0019, z0_m: 0.4, grazing_term_m: 0.0001, grazing_from_deg: 60.0}
lateral_noise: {enabled: true, sigma0_px: 0.8, slope_px: 0.035, edge_jump_m: 0.02}
quantization: {enabled: true, subpixel: 8}
