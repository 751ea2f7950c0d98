# McGill (McGill University). Seed 10.1.1: good vision and localisation, but
# slow locomotion and late reactions: "the McGill robots would continue their
# current plan of action long after (3-4 seconds) the ball had been
# intercepted and was gone". Expressed as reaction_ticks 88 (3.5 s at 40 ms a
# tick) and a slow walk; a long ball memory (it keeps walking at a ball that
# has gone). Localisation: the seed's method (they localised well).
# NOT EXPRESSIBLE: the time wasted looking for landmarks (no per-team head
# scan policy in the team config yet).
display_name: McGill
walk:
  walk_type: 1
  pg: 90                          # 0.72 s per step
  max_forward_m_per_step: 0.07    # about 580 cm/min
  max_left_m_per_step: 0.03
  max_turn_deg_per_step: 25
simple_behaviour:
  behind_ball_m: 0.18
  aligned_rad: 0.5
  search_turn_fraction: 0.5
  reaction_ticks: 88              # 3.5 s late
  ball_memory_s: 3.0
localisation:
  method: seed
behaviour:
  # Seed roles; its lateness is simple_behaviour.reaction_ticks (the percept
  # delay line applies to every behaviour).
  kind: seed
  call_hysteresis_s: 2.0
