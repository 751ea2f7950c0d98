# McGill (McGill University). Seed 10.1.1: good vision and localisation, but
# slow locomotion and late reactions: "the McGill robots would continue their
# current plan of action long after (3-4 seconds) the ball had been
# intercepted and was gone". Expressed as a reaction delay of 88 ticks (3.5 s
# at 40 ms a tick: its world model keeps acting on where the ball was) and a
# slow walk. Localisation: the seed's method (they localised well).
# NOT EXPRESSIBLE: the time wasted looking for landmarks (no per-team head
# scan policy in the team config yet).
display_name: McGill
walk:
  walk_type: 1
  pg: 90                          # 0.72 s per step
  max_forward_m_per_step: 0.07    # about 580 cm/min
  max_left_m_per_step: 0.03
  max_turn_deg_per_step: 25
reaction:
  delay_ticks: 88                 # 3.5 s late
localisation:
  method: seed
behaviour:
  # Seed roles; its lateness is reaction.delay_ticks (the percept delay
  # applies to every behaviour).
  kind: seed
  call_hysteresis_s: 2.0
