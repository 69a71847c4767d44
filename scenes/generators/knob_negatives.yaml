# The default design space with the knob-sized look-alikes that hold the Type 1 margins drawn more
# often and nearer the handle: a dataset's `generated.val_config` (session 28, issue 15;
# docs/ENSEMBLE.md). On the default dataset's val split only 4 door-stop and 23 card-reader images
# lie within 12 cm of a door edge inside the opening, where dev's knob-sized false positives are;
# val sets the margins, so it must hold them. Towel bars and handrails keep their share of a scene
# (more look-alikes per scene, the same weight), so Type 2's basis stays what it was. Every other
# key is the default's.
description: the default design space, with the knob-sized look-alikes four times as often
look_alikes:
  count: [1, 7]
  p_near_handle: 0.6
  kinds: {door_stop: 4, card_reader: 4, deadbolt_thumbturn: 3, key_cylinder: 3, coat_hook: 2,
          towel_bar: 1, handrail: 1, thermostat: 1, light_switch: 1, sign: 1, push_plate: 1,
          kick_plate: 1, hinge: 1, fire_alarm_pull: 1, outlet: 1, sanitizer_dispenser: 1,
          mail_slot: 1, door_number_plaque: 1}
