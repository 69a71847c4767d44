# The exam: 320 generated scenes (scenes/generators/default.yaml) from seeds 900,000–900,319, a
# range nothing else in the project uses (scenes/generators/README.md; suite_test's SeedRanges
# test checks every dataset config and every other suite). Nothing is trained, tuned or chosen by
# running it: choices are made on train/val and the dev suite, the exam is run to report
# (docs/ENSEMBLE.md). 20 views per scene drawn over the approach envelope, the head aimed from the
# door's map position with a prior's error (never at the true handle), the detector given the
# nominal camera pose: 6,400 views, about 38% of the scenes without a handle.
suite: exam
seed: 900000
sensor: xtion
model: default
defaults:
  approach:
    random: {count: 20, distance_m: [0.7, 1.5], lateral_m: [-0.3, 0.3], yaw_deg: [-40, 40]}
gates:
  max_fp_rate: 0.001
  min_recall: 0.95
  max_grasp_error_m: {median: 0.015, p95: 0.04}
  max_wrong_type_rate: 0.02
  min_side_accuracy: 0.95
scenarios:
  - generated: {config: default, seeds: [900000, 900319]}
