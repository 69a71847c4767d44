# The second dev suite (session 17): 320 generated scenes from seeds 300,200–300,519, inside the
# dev range (scenes/generators/README.md) and disjoint from dev.yaml's 300,000–300,199, 10 views
# each over the approach envelope (3,200 views), head and camera pose as on the exam. dev.yaml's
# 200 scenes had been chosen on for ten sessions: its false-positive views had fallen to 3 while
# the exam's stayed at 65 (session 16), so choices are now made on both dev suites together; the
# exam is still only reported.
suite: dev2
seed: 300200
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
  - generated: {config: default, seeds: [300200, 300519]}
