# Humboldt Heroes (Humboldt University Berlin). Seed 10.1.3: a powerful kick
# that sends the ball the full length of the field with very little
# directional control; weak vision; strikers that fail to chase the ball
# after the kick; localisation problems (knocked the ball the wrong way).
# The hard, undirected kick is expressed as kicking from far, whatever the
# aim, without aligning first; the localisation problems as dead reckoning
# only. NOT EXPRESSIBLE: the kick's power itself (no kick strength in the
# team config), the failure to chase after the kick (the seed's Forward
# always chases) and per-team vision errors.
display_name: Humboldt Heroes
walk:
  walk_type: 1
  pg: 80                          # 0.64 s per step
  max_forward_m_per_step: 0.085   # about 800 cm/min
  max_left_m_per_step: 0.035
  max_turn_deg_per_step: 30
reaction:
  delay_ticks: 6
localisation:
  method: dead_reckoning
behaviour:
  # A powerful kick with very little directional control (seed 10.1.3):
  # kicks from far, whatever the aim, without aligning first.
  kind: seed
  kick_range_m: 0.7
  kick_aim_deg: 80
  kick_heading_deg: 20
  kick_align_steps: 0
  charge_line_up_deg: 60
