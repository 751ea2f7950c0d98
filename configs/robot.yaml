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
walk_limits:             # the direct walk (worldsim --legs off) only
  max_forward_mps: 0.20  # the seed's fastest: 1200 cm/min
  max_left_mps: 0.12
  max_turn_degps: 120
ir:
  min_range_m: 0.10
  max_range_m: 0.80
  no_target_m: 1.501
  pitch_cutoff_deg: -15
# PWalk's odometry calibration equations (seed 6.5), per walk type: the
# step achieved = gain x commanded + offset (cm, degrees per step). Fitted
# in simulation by `legged walk-eval --no-calibration --fit-calibration`
# (seed 1, 400 deg/s motors, 2 % slip; docs/locomotion.md). A walk profile
# may carry its own for its stance.
odometry_calibration:
  fast_trot:
    forward_gain: 0.964
    forward_offset_cm: 0.046
    left_gain: 0.954
    left_offset_cm: 0.002
    turn_gain: 0.662
    turn_offset_deg: 0.011
  trot:
    forward_gain: 0.951
    forward_offset_cm: -0.116
    left_gain: 0.971
    left_offset_cm: 0.000
    turn_gain: 0.709
    turn_offset_deg: -0.002
