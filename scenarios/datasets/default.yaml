# The default training dataset (`doorsim dataset`; since session 8, issue 15): the catalogue's
# training data as in catalogue.yaml, plus generated scenes (scenes/generators/default.yaml) from
# the reserved dataset seed ranges (scenes/generators/README.md; never the dev suite's
# 300,000-309,999 or the exam's 900,000-909,999), rendered as a suite run renders them: the head
# aimed from the door prior, the detector given the nominal camera pose. Each generated seed is one
# design (its own family), so no design is in two splits. Type 0 candidates are capped per view:
# clutter gives tens a view. The test range moved from 210,000-210,099 (looked at in session 6) to
# 211,000-211,099 in session 8, so the test split is again unseen. On the dev suite the ensemble
# trained on it lets through a fifth of the catalogue-trained one's false-positive views
# (docs/ENSEMBLE.md, session 8). The generated val range grew from 100 to 400 seeds in session
# 18: the margins are chosen on val's answers, and with 250 answers per type a precision of 0.995
# could not be told from 0.98, so the margins moved with every change of a few images. Since
# session 28 val's designs come from scenes/generators/knob_negatives.yaml (the default design
# space with door stops, card readers, thumbturns and key cylinders four times as often, near the
# handle): the default val's margins promised a precision of 0.995 and gave 0.986-0.989 on the dev
# suites; with this val and knobs from 2.5 cm across they give 0.995 (docs/ENSEMBLE.md).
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
  val_config: knob_negatives
  train: [100000, 100399]
  val: [200000, 200399]
  test: [211000, 211099]
  views: {train: 5, val: 5, test: 4}
