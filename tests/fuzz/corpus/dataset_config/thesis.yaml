# A thesis-sized dataset (doorsim dataset --config scenarios/datasets/thesis.yaml): about 2,400
# training images, as the thesis had — what the thesis grid's timing target is measured on
# (docs/PERFORMANCE.md) — with the default's ensemble-training and test splits. The default
# (default.yaml) has twice the training views. Everything else as there: split by family, every
# view a catalog scene variant, a pose drawn from the approach envelope, the head aimed at the
# handle (the door centre where there is none), a fresh sensor seed; every candidate labelled
# from truth.
seed: 2014
sensor: xtion
variants_per_scene: 3          # variant 0 is the catalog scene itself
views_per_variant: {train: 11, val: 14, test: 4}
envelope:
  distance_m: [0.7, 1.5]
  lateral_m: [-0.3, 0.3]
  yaw_deg: [-40, 40]
  head_jitter_deg: 4           # pan and tilt noise around the aim point
splits:
  train: [oak_panel, white_office, grey_steel, blue_classroom, hospital, apartment, corridor_wall]
  val: [hotel_room, utility]   # the ensemble-training split
  test: [dark_walnut, narrow_pine]
