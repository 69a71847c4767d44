# The default design space of `doorsim scenes generate` (scenes/generators/README.md: the seed
# ranges reserved for training, tuning and the exam). Every value below is drawn uniformly from
# its [from, to] range; {name: weight} maps pick one name with probability weight / sum; `p_*`
# are probabilities. Leaving a key out keeps the default shown here. Sizes are metres.
description: doors, walls, handles, look-alikes and clutter of ordinary buildings
wall:
  p_no_door: 0.12            # a plain wall with no opening (and so no handle)
  width_m: [3.0, 5.0]
  grey: [0.35, 0.95]         # brightness; each colour channel then scaled by up to ±8%
  material: {matte: 3, painted: 2}
floor:
  grey: [0.2, 0.6]           # channels scaled by up to ±15%
door:
  width_m: [0.7, 1.0]
  height_m: [1.95, 2.15]
  thickness_m: [0.035, 0.05]
  recess_m: [0.0, 0.04]      # leaf face behind the wall surface: flush to 4 cm deep
  p_ajar: 0.2                # the leaf stands open, away from the robot, by ajar_deg
  ajar_deg: [3, 30]
  material: {painted: 3, matte: 2, brushed: 1, glass: 0.25, dark: 0.25}   # glass: a glazed leaf (the
                             # sensor sees through it); dark: black paint (returns fade with range)
  grey: [0.1, 0.95]          # channels scaled by up to ±30%: white, wood tones, greys, tints
casing:
  p: 0.6                     # an architrave around the opening; otherwise none
  width_m: [0.04, 0.1]
  depth_m: [0.008, 0.03]     # how far it stands out of the wall
handle:
  p_none: 0.3                # doors without a handle (with p_no_door: 38% of scenes have none)
  # kinds: {lever: 2, knob: 1}   # default: every handle kind (fixture_kinds) equally
  material: {matte: 1, painted: 1, brushed: 1, chrome: 1, dark: 0.4}   # dark: black matte / rubber
  height_m: [0.85, 1.10]     # centre height; each kind's own limits also apply
  backset_m: [0.055, 0.075]  # knobs and levers: spindle to the latch edge
  pull_backset_m: [0.10, 0.30]  # pulls: centre to the latch edge (the part must stay on the leaf)
  # Every size parameter of the kind (rose, neck, length, diameter, ...) is drawn over its whole
  # range in fixture_kinds; painted and matte parts get a random colour half of the time.
look_alikes:
  count: [0, 5]              # door- and wall-mounted Type 0 fixtures per scene
  # kinds: {deadbolt_thumbturn: 1}   # default: every look-alike kind equally
  p_near_handle: 0.4         # placed at the handle's height ±25 cm, within 25 cm of it (door) or
                             # just beyond the casing on the latch side (wall); otherwise half of
                             # them at 0.7–1.2 m, the rest anywhere 0.15–2.0 m the kind allows
  material: {matte: 1, painted: 1, brushed: 1, chrome: 1, dark: 0.4}
clutter:
  count: [0, 3]              # furniture and objects beside the door, within a metre of its casing,
                             # 0–40 cm out from the wall (or on it: radiators, pipes)
  # kinds: {desk: 1}         # default: every clutter kind equally
max_redraws: 50              # per part of a scene: past it, the config cannot fit (an input error)
