# UPennalizers (University of Pennsylvania). Not described in the seed
# report; ASSUMED: a mid-table team, standard trot, slower and less accurate
# than UNSW.
display_name: UPennalizers
walk:
  walk_type: 1
  pg: 80                          # 0.64 s per step
  max_forward_m_per_step: 0.085   # about 800 cm/min
  max_left_m_per_step: 0.035
  max_turn_deg_per_step: 28
reaction:
  delay_ticks: 5
localisation:
  method: seed
behaviour:
  # Seed roles, a little less accurate than UNSW (ASSUMED).
  kind: seed
  kick_aim_deg: 30
