# The default design space with the look-alikes the default ensemble confuses with handles drawn
# more often and nearer the handle: a dataset's `generated.train_config` for hard negatives (the
# train split only; val, which sets the margins, and test keep `default`). The kinds weighted up
# are those that set the val margins or made the false-positive views of sessions 10-15 (towel
# bars and their chrome fragments, card readers, deadbolt thumbturns, handrails, thermostats,
# door stops, coat hooks: docs/ENSEMBLE.md). Every other key is the default's.
description: the default design space, with the hard look-alikes four times as often
look_alikes:
  count: [1, 6]
  p_near_handle: 0.6
  kinds: {towel_bar: 4, card_reader: 4, deadbolt_thumbturn: 3, key_cylinder: 2, handrail: 3, thermostat: 2,
          door_stop: 2, coat_hook: 2, sign: 1, light_switch: 1, push_plate: 1, kick_plate: 1, hinge: 1,
          fire_alarm_pull: 1, outlet: 1, sanitizer_dispenser: 1, mail_slot: 1, door_number_plaque: 1}
