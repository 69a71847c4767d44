# knob_negatives with more look-alikes a scene (1–9 instead of 1–7) and towel bars and handrails
# three times as often: a val split that holds both what sets Type 1's margins (door stops, card
# readers by the latch) and what sets Type 2's (bar fragments on the leaf), so that no three scenes
# decide either (session 33, issue 15; docs/ENSEMBLE.md). Measured as the default dataset's
# `generated.val_config` with the E10 stacking (WE10): chosen by the rule on dev, not yet the
# default. Every other key is the default's.
description: knob_negatives with up to 9 look-alikes a scene and towel bars and handrails three times as often
look_alikes:
  count: [1, 9]
  p_near_handle: 0.6
  kinds: {door_stop: 4, card_reader: 4, deadbolt_thumbturn: 3, key_cylinder: 3, coat_hook: 2,
          towel_bar: 3, handrail: 3, thermostat: 1, light_switch: 1, sign: 1, push_plate: 1,
          kick_plate: 1, hinge: 1, fire_alarm_pull: 1, outlet: 1, sanitizer_dispenser: 1,
          mail_slot: 1, door_number_plaque: 1}
