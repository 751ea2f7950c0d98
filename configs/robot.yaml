# The robot's body, head and camera (DESIGN section 8). Metres, degrees
# where the key says _deg.
camera:
  width_px: 88           # the seed's medium resolution
  height_px: 60
  hfov_deg: 57.6
  vfov_deg: 47.8
head:
  tilt_min_deg: -80
  tilt_max_deg: 3
  pan_min_deg: -93
  pan_max_deg: 93
  neck_height_m: 0.12
  neck_forward_m: 0.10
  snout_length_m: 0.06
  max_speed_degps: 340
body:
  length_m: 0.24
  width_m: 0.12
  mass_kg: 1.6
  uniform_height_m: 0.06
  uniform_size_m: 0.08
walk_limits:             # the foundation's direct walk (until legs move bodies)
  max_forward_mps: 0.20  # the seed's fastest: 1200 cm/min
  max_left_mps: 0.12
  max_turn_degps: 120
ir:
  min_range_m: 0.10
  max_range_m: 0.80
  no_target_m: 1.501
  pitch_cutoff_deg: -15
