# The far suite (issue 19): what a robot sees from 2.5–4 m, beyond the detector's operating
# envelope (max_range_m 2.5 m), through the RealSense D435 profile, whose range (to 10 m) reaches
# as far as the real recordings' false positives did (glass-door jambs, blank leaves, posters,
# walls at 2.5–5 m). Nothing from there may be accepted: every candidate must come out "out of
# envelope", and any accepted answer is a false positive. Catalogue scenes with and without
# handles, 8 × 4 distances × 3 lateral × 3 yaw = 288 views (0 false positives in 288 bounds the
# rate by 1.0%, hence the 0.02 limit). Handles seen from here are beyond the envelope and not
# counted in recall. The exam (exam.yaml) should get far views like these in its next revision.
suite: far
seed: 4000
sensor: realsense_d435
model: default
defaults:
  approach:
    sweep: {distance_m: [2.5, 4.0, 4], lateral_m: [-0.3, 0.3, 3], yaw_deg: [-30, 30, 3]}
  head: look_at_door
  repeats: 1
gates:
  max_fp_rate: 0.02
scenarios:
  - scenes: [oak_lever_matte, hotel_lever_chrome, classroom_pull_bar_painted, office_knob_chrome, oak_blank_door, wall_plain,
             wall_switches_sign, steel_plates_only]
