# The simple chase-and-push behaviour (robot/behaviour/
# simple_behaviour.h) on UNSW's walk and localisation: the baseline the
# seed's roles are measured against (`legged match-eval --home unsw --away
# simple`). Not a RoboCup 2000 team.
display_name: Simple Baseline
walk:
  walk_type: 0
  pg: 65
  max_forward_m_per_step: 0.104
  max_left_m_per_step: 0.04
  max_turn_deg_per_step: 30
simple_behaviour:
  behind_ball_m: 0.18
  aligned_rad: 0.45
  search_turn_fraction: 0.7
  ball_memory_s: 1.5
localisation:
  method: seed
behaviour:
  kind: simple
