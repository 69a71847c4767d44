# The third dev suite (session 21): the hard look-alikes. 320 generated scenes from seeds
# 300,520–300,839, inside the dev range (scenes/generators/README.md) and disjoint from dev.yaml's
# and dev2.yaml's, drawn from scenes/generators/hard_negatives.yaml: the default design space with
# 1–6 look-alikes a scene, towel bars, card readers, thumbturns and handrails four or three times
# as often, and 60% of them near the handle. 10 views each over the approach envelope (3,200
# views), head and camera pose as on the exam. Towel bars are 42 of the exam's 61 false-positive
# views with session 21's default but 2–3 a seed on dev2: too few to choose against. Here they are
# common, so a choice against them can be made on the dev range; the exam still only reports.
suite: dev3
seed: 300520
sensor: xtion
model: default
detector: /tmp/a/lead15.yaml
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
  - generated: {config: hard_negatives, seeds: [300520, 300839]}
