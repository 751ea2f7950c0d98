# UNSW United 2000: the seed's own team. Fast trot defaults (seed appendix):
# PG 65 (0.52 s per step), about 1200 cm/min forward.
display_name: UNSW United
walk:
  walk_type: 0
  pg: 65
  max_forward_m_per_step: 0.104   # 1200 cm/min at 0.52 s per step
  max_left_m_per_step: 0.04
  max_turn_deg_per_step: 30
localisation:
  # The seed's own method (report chapter 5): dead reckoning, triangulation
  # from two beacons seen while standing, single-beacon nudges, goal heading.
  method: seed
  # Improvements beyond the report (docs/localisation.md): triangulation
  # conditioning, outlier gating, field clamp, ball replacement. false: the
  # report's rules exactly.
  seed_improvements: true
behaviour:
  # The seed's own roles and parameters (chapters 7 and 8, docs/behaviour.md).
  kind: seed
  # Measured (docs/behaviour.md): in this simulation the kick (trap, align,
  # walk type 2) loses more than it gains against the simple baseline (5 of
  # 10 won with it, 10 of 10 without), so UNSW charges (dribble/bunt) instead.
  kick_enabled: false
  # Measured too (docs/behaviour.md, after the side-bias fix, 40 matches
  # from both sides and with colours alternated): with the ball call on,
  # teamcomm made UNSW lose to itself without teamcomm (12 won, 24 lost);
  # with it off (teamcomm still gives the penalty fence and the shared
  # ball) 22 won, 10 lost.
  call_ball: false
  # Measured (docs/behaviour.md): backing up from teammates' reports (the
  # seed saw its teammates; teamcomm off never backs up) cost teamcomm on
  # possession; 0 keeps only the backup from a teammate overlapping it.
  teammate_backoff_m: 0.0
