legged_add_unit_test(launch_tests SOURCES progress_line_test.cpp LIBS legged_launch)
legged_add_unit_test(tournament_launch_tests
  SOURCES tournament_teams_test.cpp shootout_kick_test.cpp tournament_progress_test.cpp
  LIBS legged_tournament_command)
# The walk-eval harness test, once launch/eval defines legged_walk_eval.
if(TARGET legged_walk_eval)
  legged_add_unit_test(launch_walk_eval_test SOURCES walk_eval_test.cpp LIBS legged_walk_eval)
endif()
