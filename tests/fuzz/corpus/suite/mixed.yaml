# A fuzz seed: every kind of scenario (catalogue scene, inline spec, generated range), every approach
# form and head form, the suite-level keys and per-kind gates.
suite: mixed
seed: 12
sensor: kinect_v1
model: default
head_prior: {along_m: 0.1, height_m: 0.05}
extrinsics_error: {angle_deg: 0.5, offset_m: 0.005}
defaults:
  approach:
    random: {count: 3, distance_m: [0.7, 1.5], lateral_m: [-0.3, 0.3], yaw_deg: [-40, 40]}
  head: door_prior
  repeats: 2
  gates: {max_fp_rate: 0.5}
gates:
  max_fp_rate: 0.001
  min_recall: 0.95
  min_recall_lower_bound: 0.9
  max_grasp_error_m: {median: 0.015, p95: 0.04}
  max_wrong_type_rate: 0.02
  min_side_accuracy: 0.95
  by_kind: {lever: {min_recall: 0.9}, knob: {min_recall_lower_bound: 0.8}}
  by_finish: {chrome: {min_recall: 0.5}}
scenarios:
  - scene: oak_lever_matte
    name: oak
    approach:
      sweep: {distance_m: [0.8, 1.4, 3], lateral_m: [0.0], yaw_deg: [-20, 20, 2]}
    head: [10, 20]
  - name: inline
    spec:
      family: fuzz_inline
      door: {width: 0.9, hinge_side: right}
      fixtures:
        - {kind: lever, height: 1.0, material: chrome}
    head: look_at_handle
  - generated: {config: default, seeds: [300000, 300002]}
    approach:
      poses: [[1.0, 0.0, 0.0]]
    head: look_at_door
