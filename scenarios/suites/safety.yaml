# The safety suite: every catalog door and distractor wall — every handle type and finish, every
# look-alike distractor, blank doors and walls — over the detector's approach envelope
# (0.7–1.5 m, ±0.3 m lateral, ±40° yaw, head on the handle or the door centre), two sensor seeds
# per pose: 3,870 views. The false-positive gate needs zero false positives: 0 in 3,870 views
# bounds the per-view rate by 0.077% (one-sided 95% Clopper–Pearson), under the 0.1% limit.
# Far views (issue 19): 8 scenes from 2.5–3.4 m (beyond the detector's max_range_m, 2.5 m; the
# Xtion returns nothing past 3.5 m, so suites/far.yaml goes to 4 m with the RealSense profile),
# where real frames showed false positives on jambs, blank leaves and walls; every candidate there
# must be "out of envelope", and a false positive from there fails the gate like any other
# (8 × 3 distances × 3 lateral × 3 yaw × 2 seeds = 432 views: 4,302 in all).
suite: safety
seed: 2014
sensor: xtion
model: default
defaults:
  approach:
    sweep: {distance_m: [0.7, 1.5, 3], lateral_m: [-0.3, 0.3, 3], yaw_deg: [-40, 40, 5]}
  head: look_at_handle
  repeats: 2
gates:
  max_fp_rate: 0.001
  min_recall: 0.97
  max_grasp_error_m: {median: 0.02, p95: 0.05}
  max_wrong_type_rate: 0.02
  min_side_accuracy: 0.95
scenarios:
  # Doors with a handle (Type 1 knobs, Type 2 levers and pull bars), every finish.
  - scenes: [apartment_knob_chrome_hinges, apartment_knob_deadbolt, apartment_lever_painted, classroom_knob_brushed,
             classroom_lever_brushed, classroom_pull_bar_painted, hospital_lever_chrome_sign, hospital_lever_kick_plate,
             hospital_pull_bar, hotel_knob_brushed, hotel_lever_chrome, hotel_lever_matte, oak_ajar_lever,
             oak_knob_brushed, oak_lever_chrome, oak_lever_matte, office_knob_chrome, office_lever_brushed,
             office_lever_painted, pine_knob_matte, pine_knob_painted, pine_lever_brushed, steel_lever_painted,
             steel_pull_bar_brushed, steel_pull_bar_matte, utility_knob_painted, utility_lever_matte,
             utility_pull_bar_matte, walnut_knob_chrome, walnut_lever_chrome, walnut_pull_bar_chrome]
    gates: {max_fp_rate: 0.05}
  # No handle at all: every detection accepted here is a false positive.
  - scenes: [apartment_locks_only, hospital_push_plate_only, hotel_sign_reader, oak_blank_door, office_hinges_stop_hook,
             steel_plates_only, walnut_bolt_only, wall_card_reader, wall_coat_hooks, wall_door_stop_switch, wall_plain,
             wall_switches_sign]
    head: look_at_door
    gates: {max_fp_rate: 0.05}
  # Far: beyond the operating envelope. No handle there counts towards recall (handles beyond
  # the envelope), every accepted answer is a false positive. 54 views each: with none, the 95%
  # upper bound of the rate is 5.4%, so their per-scenario gate is 6% (the suite's 0.1% gate
  # covers them all together).
  - name: far_oak_lever_matte
    scene: oak_lever_matte
    approach: {sweep: {distance_m: [2.5, 3.4, 3], lateral_m: [-0.3, 0.3, 3], yaw_deg: [-30, 30, 3]}}
    head: look_at_door
    gates: {max_fp_rate: 0.06}
  - name: far_hotel_lever_chrome
    scene: hotel_lever_chrome
    approach: {sweep: {distance_m: [2.5, 3.4, 3], lateral_m: [-0.3, 0.3, 3], yaw_deg: [-30, 30, 3]}}
    head: look_at_door
    gates: {max_fp_rate: 0.06}
  - name: far_classroom_pull_bar_painted
    scene: classroom_pull_bar_painted
    approach: {sweep: {distance_m: [2.5, 3.4, 3], lateral_m: [-0.3, 0.3, 3], yaw_deg: [-30, 30, 3]}}
    head: look_at_door
    gates: {max_fp_rate: 0.06}
  - name: far_office_knob_chrome
    scene: office_knob_chrome
    approach: {sweep: {distance_m: [2.5, 3.4, 3], lateral_m: [-0.3, 0.3, 3], yaw_deg: [-30, 30, 3]}}
    head: look_at_door
    gates: {max_fp_rate: 0.06}
  - name: far_oak_blank_door
    scene: oak_blank_door
    approach: {sweep: {distance_m: [2.5, 3.4, 3], lateral_m: [-0.3, 0.3, 3], yaw_deg: [-30, 30, 3]}}
    head: look_at_door
    gates: {max_fp_rate: 0.06}
  - name: far_wall_plain
    scene: wall_plain
    approach: {sweep: {distance_m: [2.5, 3.4, 3], lateral_m: [-0.3, 0.3, 3], yaw_deg: [-30, 30, 3]}}
    head: look_at_door
    gates: {max_fp_rate: 0.06}
  - name: far_wall_switches_sign
    scene: wall_switches_sign
    approach: {sweep: {distance_m: [2.5, 3.4, 3], lateral_m: [-0.3, 0.3, 3], yaw_deg: [-30, 30, 3]}}
    head: look_at_door
    gates: {max_fp_rate: 0.06}
  - name: far_steel_plates_only
    scene: steel_plates_only
    approach: {sweep: {distance_m: [2.5, 3.4, 3], lateral_m: [-0.3, 0.3, 3], yaw_deg: [-30, 30, 3]}}
    head: look_at_door
    gates: {max_fp_rate: 0.06}
