# A fuzz seed: a small dataset config with every top-level key.
seed: 5
sensor: xtion
variants_per_scene: 2
views_per_variant: {train: 2, val: 1, test: 1}
envelope: {distance_m: [0.8, 1.4], lateral_m: [-0.2, 0.2], yaw_deg: [-30, 30], head_jitter_deg: 2}
head: door_prior
extrinsics_error: {angle_deg: 0.5, offset_m: 0.005}
max_type0_per_view: 4
splits:
  train: [oak_panel]
  val: [narrow_pine]
  test: [dark_walnut]
scenes: [oak_lever_matte, pine_knob_matte, walnut_knob_chrome]
