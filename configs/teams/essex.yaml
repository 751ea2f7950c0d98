# Essex Rovers (University of Essex), new in 2000. Seed 10.1.2: "unable to
# compete in this match [v UNSW] due to technical difficulties"; that
# forfeit is in configs/tournaments/robocup2000.yaml, not here (a team config
# cannot express a forfeit). Their play is not described; ASSUMED: the
# weakest team, slowest walk, least accurate, late reactions, dead reckoning.
display_name: Essex Rovers
walk:
  walk_type: 1
  pg: 100                         # 0.8 s per step
  max_forward_m_per_step: 0.065   # about 490 cm/min
  max_left_m_per_step: 0.025
  max_turn_deg_per_step: 22
reaction:
  delay_ticks: 15
localisation:
  method: dead_reckoning
behaviour:
  # Seed roles, less accurate: kicks from a wide aim, lines up loosely (ASSUMED).
  kind: seed
  kick_aim_deg: 40
  charge_line_up_deg: 45
  kick_align_steps: 1
