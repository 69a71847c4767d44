# The demo set that `doorsim demo` renders (the README's Quick start): one view per scene, from an
# approach written relative to the door (distance_m, lateral_m, yaw_deg), head aimed at the
# handle (or at the door centre where there is none).
views:
  - {scene: oak_lever_chrome, approach: [1.0, 0.0, 0.0]}
  - {scene: oak_knob_brushed, approach: [1.2, 0.2, 15.0]}
  - {scene: office_lever_painted, approach: [1.0, -0.2, -20.0]}
  - {scene: steel_pull_bar_brushed, approach: [1.4, 0.0, 0.0]}
  - {scene: walnut_knob_chrome, approach: [0.9, 0.1, 10.0]}
  - {scene: hospital_lever_kick_plate, approach: [1.3, 0.0, -10.0]}
  - {scene: hotel_lever_chrome, approach: [1.1, 0.0, 25.0]}
  - {scene: apartment_locks_only, approach: [1.0, 0.0, 0.0]}
  - {scene: wall_switches_sign, approach: [1.2, 0.0, 0.0]}
