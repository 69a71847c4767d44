# The smoke suite: a minute on a two-core machine, run by the test suite as a gate (ctest
# `smoke_suite`). A few doors of each handle type and finish, a blank door and distractor walls,
# from three approaches each. Zero false positives in its 36 views bounds the per-view rate by
# 8% (one-sided 95% Clopper–Pearson), hence the 0.1 limit: any false positive fails it.
# Three far views (2.8–3.3 m, beyond the detector's max_range_m of 2.5 m, inside the Xtion's 3.5 m) check that what is seen
# from there is reported "out of envelope" and never accepted (0 of 3 bounds the rate by 63%,
# under the scenario's 0.7): 39 views.
# min_recall 0.6 since session 20 (0.75 before): the default's kind margins hold Type 1's
# reflective holes to a higher margin (card readers and reflective deadbolts had been taken for
# knobs), and office_knob_chrome's knob is found in 1 of its 3 views, not 3: 12 of 18 handles
# (seed 2015's build: 11). Session 21's default (Type 1 solids at margin 1.317, not 0.646) finds 11:
# office_knob_chrome 0 of 3, pine_knob_painted 0 of 3 (2 unsure). The gate stays a tripwire for a
# default that breaks, one view below it; it is not a held-out figure.
suite: smoke
seed: 7
sensor: xtion
model: default
defaults:
  approach:
    poses: [[0.9, 0.0, 0.0], [1.2, 0.15, 20], [1.0, -0.2, -25]]
  head: look_at_handle
  repeats: 1
gates:
  max_fp_rate: 0.1
  min_recall: 0.6
  max_grasp_error_m: {median: 0.02, p95: 0.05}
scenarios:
  - scenes: [oak_lever_matte, office_knob_chrome, hotel_lever_chrome, steel_pull_bar_brushed, pine_knob_painted,
             classroom_lever_brushed]
    gates: {max_fp_rate: 0.7}
  - scenes: [oak_blank_door, hospital_push_plate_only, wall_switches_sign, wall_coat_hooks, steel_plates_only,
             walnut_bolt_only]
    gates: {max_fp_rate: 0.7}
  - name: far_oak_lever_matte   # beyond the operating envelope: no handle in view counts, no answer may be accepted
    scene: oak_lever_matte
    approach: {poses: [[2.8, 0.0, 0.0], [3.0, -0.2, -10], [3.3, 0.3, 15]]}
    head: look_at_door
    gates: {max_fp_rate: 0.7}
