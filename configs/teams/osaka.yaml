# Baby Tigers (Osaka University). The seed report says nothing of their play;
# ASSUMED: a mid-table 1999 team (taken as 1999's fourth in
# configs/tournaments/robocup2000.yaml), a standard trot, somewhat slower and
# less accurate than UNSW.
display_name: Baby Tigers
walk:
  walk_type: 1
  pg: 80                          # 0.64 s per step
  max_forward_m_per_step: 0.09    # about 850 cm/min
  max_left_m_per_step: 0.035
  max_turn_deg_per_step: 30
reaction:
  delay_ticks: 3
localisation:
  method: seed
behaviour:
  # Seed roles, a little less accurate than UNSW (ASSUMED).
  kind: seed
  kick_aim_deg: 30
