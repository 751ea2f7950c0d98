# Unit tests of legged_localisers (seed method and MCL) on a small simulated
# scenario (sim_scenario.h).
legged_add_unit_test(localisation_tests SOURCES
  sim_scenario.cpp
  seed_update_test.cpp
  seed_localiser_test.cpp
  seed_models_test.cpp
  mcl_localiser_test.cpp
  LIBS legged_localisers)

# The brain's localisation world model and the team config section choosing it.
legged_add_unit_test(localised_world_model_test SOURCES localised_world_model_test.cpp
  LIBS legged_robot_core legged_localisers)

# The loc-eval harness (launch/eval/loc_eval.h) on short scenarios.
legged_add_unit_test(loc_eval_test SOURCES loc_eval_test.cpp LIBS legged_loc_eval)

# Recognised robots into the obstacle model (seed 9.2.4).
legged_add_unit_test(obstacle_feed_test SOURCES obstacle_feed_test.cpp LIBS legged_robot_core legged_localisers)
