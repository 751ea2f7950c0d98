# UNSW United 2000: the seed's own team. Fast trot defaults (seed appendix):
# PG 65 (0.52 s per step), about 1200 cm/min forward.
display_name: UNSW United
walk:
  walk_type: 0
  pg: 65
  max_forward_m_per_step: 0.104   # 1200 cm/min at 0.52 s per step
  max_left_m_per_step: 0.04
  max_turn_deg_per_step: 30
simple_behaviour:
  behind_ball_m: 0.18
  aligned_rad: 0.45
  search_turn_fraction: 0.7
  ball_memory_s: 1.5
localisation:
  # The seed's own method (report chapter 5): dead reckoning, triangulation
  # from two beacons seen while standing, single-beacon nudges, goal heading.
  method: seed
