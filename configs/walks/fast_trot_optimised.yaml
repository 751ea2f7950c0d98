# Walk profile found by `legged walk-optimise --walk-type 0 --seed 1 --evaluations 300
# --seconds 6`: 2450 cm/min forward in simulation against 1118 cm/min for the appendix
# defaults (x2.192). Use it from a team config with walk.profile (docs/locomotion.md).
walk_type: 0
pg: 25
hf_mm: 103.894
hb_mm: 83.541
hdf_mm: 34.399
hdb_mm: 7.139
ffo_mm: 45.095
fso_mm: 10.283
bfo_mm: 20.000
bso_mm: 14.172
max_forward_m_per_step: 0.1000
odometry:
  forward_gain: 0.7776
  forward_offset_cm: 0.2205
  left_gain: 0.8302
  left_offset_cm: 0.0015
  turn_gain: 0.7798
  turn_offset_deg: 0.0223
