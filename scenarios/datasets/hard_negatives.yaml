# An experiment of session 16 (issue 15; docs/ENSEMBLE.md), not the default: the default dataset
# (default.yaml) with the train split's 400 designs drawn from scenes/generators/hard_negatives.yaml
# (the look-alikes that set the margins and made the false positives, four times as often and
# nearer the handle), val and test as in the default. It found fewer handles on dev with both
# ensemble seeds; it is kept to repeat that: `doorsim dataset --config
# scenarios/datasets/hard_negatives.yaml --out DIR`.
seed: 2026
sensor: xtion
head: door_prior
extrinsics_error: {angle_deg: 0.5, offset_m: 0.005}
max_type0_per_view: 4
variants_per_scene: 3
views_per_variant: {train: 22, val: 14, test: 4}
envelope:
  distance_m: [0.7, 1.5]
  lateral_m: [-0.3, 0.3]
  yaw_deg: [-40, 40]
  head_jitter_deg: 4
splits:
  train: [oak_panel, white_office, grey_steel, blue_classroom, hospital, apartment, corridor_wall]
  val: [hotel_room, utility]
  test: [dark_walnut, narrow_pine]
generated:
  config: default
  train_config: hard_negatives
  train: [100000, 100399]
  val: [200000, 200099]
  test: [211000, 211099]
  views: {train: 5, val: 5, test: 4}
