# The catalogue's training dataset (the default until session 8; `doorsim dataset --config
# scenarios/datasets/catalogue.yaml`): a training split twice the thesis's (4,636
# images: with 2,400, small changes to the data moved the members' answers on families they never
# saw, and the stacking MLP's margins with them, by a lot; thesis.yaml is the thesis-sized one), an
# ensemble-training split twice the thesis's (751) — the safety margins are chosen on it, and with
# ~40 images per handle type one confident error made a type's margin unreachable
# (docs/ENSEMBLE.md) — and ~190 test images; split by family so that no door design appears in
# two splits (as the thesis held out the office doors). Every view: a catalog scene variant (door
# width, handle height and backset, colours jittered within the family, handles and look-alike
# distractors in any finish, the leaf flush to 4 cm deep, half the openings without casing), a robot pose drawn from the approach envelope, the head aimed at the
# handle (the door centre where there is none), a fresh sensor seed; every candidate the detector
# reports is labelled from truth.
seed: 2014
sensor: xtion
variants_per_scene: 3          # variant 0 is the catalog scene itself
views_per_variant: {train: 22, val: 14, test: 4}
envelope:
  distance_m: [0.7, 1.5]
  lateral_m: [-0.3, 0.3]
  yaw_deg: [-40, 40]
  head_jitter_deg: 4           # pan and tilt noise around the aim point
splits:
  train: [oak_panel, white_office, grey_steel, blue_classroom, hospital, apartment, corridor_wall]
  val: [hotel_room, utility]   # the ensemble-training split
  test: [dark_walnut, narrow_pine]
