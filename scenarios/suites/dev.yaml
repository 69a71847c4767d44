# The dev suite: 200 generated scenes from seeds 300,000–300,199 (scenes/generators/README.md),
# 10 views each over the approach envelope (2,000 views), head and camera pose as on the exam.
# This is the suite to tune and choose on; the exam (exam.yaml) is only reported.
suite: dev
seed: 300000
sensor: xtion
model: default
defaults:
  approach:
    random: {count: 10, distance_m: [0.7, 1.5], lateral_m: [-0.3, 0.3], yaw_deg: [-40, 40]}
gates:
  max_fp_rate: 0.001
  min_recall: 0.95
  max_grasp_error_m: {median: 0.015, p95: 0.04}
  max_wrong_type_rate: 0.02
  min_side_accuracy: 0.95
scenarios:
  - generated: {config: default, seeds: [300000, 300199]}
