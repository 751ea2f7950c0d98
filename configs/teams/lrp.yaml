# Les 3 Mousquetaires (Laboratoire de Robotique de Paris), the 2000 runner-up.
# Seed 10.1.5: a custom crawl-style gait, slower than UNSW's and unstable
# (falls backwards, bumped over when contesting the ball); the only strategy
# is to dribble the ball toward the opponent goal, with no kick at all.
# Expressed here as: a crawl-speed trot (long step period, short steps) and
# the seed's roles without the kick, dribbling from farther and on a wider
# heading than UNSW.
# NOT EXPRESSIBLE with the current team config: the instability and falls,
# and the vision problems (red jackets and the yellow goal's shadow taken
# for the ball); the walk has no fall model and perception has no per-team
# error knobs yet.
display_name: Les 3 Mousquetaires
walk:
  walk_type: 1
  pg: 100                         # crawl: 0.8 s per step
  max_forward_m_per_step: 0.076   # about 570 cm/min
  max_left_m_per_step: 0.025
  max_turn_deg_per_step: 22
reaction:
  delay_ticks: 4
localisation:
  method: seed
behaviour:
  # Only dribbles the ball toward the opponent goal, never kicks (seed 10.1.5).
  kind: seed
  kick_enabled: false
  dribble_range_m: 0.5
  dribble_heading_deg: 25
  dribble_blind_ticks: 30
