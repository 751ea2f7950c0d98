# CM Pack'00: a crawl gait, tall and narrow, noticeably slower than UNSW
# (seed 10.1.4).
display_name: CM Pack'00
walk:
  walk_type: 1
  pg: 100
  max_forward_m_per_step: 0.08    # about 600 cm/min at 0.8 s per step
  max_left_m_per_step: 0.03
  max_turn_deg_per_step: 25
localisation:
  # CMU-99's Monte Carlo localisation with sensor resetting (Lenser & Veloso
  # 2000), as the seed report describes the competition (section 2.2).
  method: mcl
  mcl_particles: 300
behaviour:
  # Seed roles; CMU kicked hard and often (seed 10.1.4): kicks from farther
  # and with a wider aim than UNSW.
  kind: seed
  kick_range_m: 0.6
  kick_aim_deg: 35
