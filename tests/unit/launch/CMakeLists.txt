legged_add_unit_test(launch_tests
  SOURCES progress_line_test.cpp fault_schedule_test.cpp restart_policy_test.cpp match_result_test.cpp
    supervisor_test.cpp
  LIBS legged_launch)
legged_add_unit_test(tournament_launch_tests
  SOURCES tournament_teams_test.cpp tournament_progress_test.cpp tournament_page_test.cpp
  LIBS legged_tournament_command)
# The walk-eval harness and the walk optimiser.
legged_add_unit_test(launch_command_configs_test SOURCES command_configs_test.cpp LIBS legged_command_configs)
legged_add_unit_test(launch_walk_eval_test SOURCES walk_eval_test.cpp LIBS legged_walk_eval)
legged_add_unit_test(launch_kick_eval_test SOURCES kick_eval_test.cpp LIBS legged_kick_eval)
legged_add_unit_test(launch_walk_optimise_test SOURCES walk_optimise_test.cpp LIBS legged_walk_optimise)
# The match-eval harness (whole matches in one process).
legged_add_unit_test(launch_match_eval_test SOURCES match_eval_test.cpp LIBS legged_match_eval)
# The vision-eval harness (onboard vision on held-out rendered images).
legged_add_unit_test(launch_vision_eval_test SOURCES vision_eval_test.cpp LIBS legged_vision_eval)
add_dependencies(launch_vision_eval_test default_colour_table)
# The challenge harness and command (`legged challenge`).
legged_add_unit_test(launch_challenge_test SOURCES challenge_test.cpp LIBS legged_challenge_command)
# How every evaluation tool judges its targets.
legged_add_unit_test(launch_eval_targets_test SOURCES target_sheet_test.cpp LIBS legged_eval_targets)
# The shoot-out kick table and its command (`legged shootout-eval`).
legged_add_unit_test(launch_shootout_eval_test SOURCES shootout_eval_test.cpp LIBS legged_shootout_eval_command)
add_subdirectory(scenario)
add_subdirectory(view)
