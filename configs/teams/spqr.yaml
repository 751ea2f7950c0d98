# SPQR (Universita' di Roma "La Sapienza"), new in 2000. Not described in the
# seed report; ASSUMED: a weaker new team, slower walk, less accurate pushing,
# late-ish reactions, dead reckoning only.
display_name: SPQR
walk:
  walk_type: 1
  pg: 90                          # 0.72 s per step
  max_forward_m_per_step: 0.07    # about 580 cm/min
  max_left_m_per_step: 0.03
  max_turn_deg_per_step: 24
reaction:
  delay_ticks: 10
localisation:
  method: dead_reckoning
behaviour:
  # Seed roles, less accurate: kicks from a wide aim, lines up loosely (ASSUMED).
  kind: seed
  kick_aim_deg: 40
  charge_line_up_deg: 45
  kick_align_steps: 1
