# Unit tests of the referee's pure core and of the kick-off placement it uses.
legged_add_unit_test(referee_core_test SOURCES referee_core_test.cpp LIBS legged_referee_core)
legged_add_unit_test(referee_rules_def_test SOURCES rules_def_test.cpp LIBS legged_referee_core)
legged_add_unit_test(referee_fouls_test SOURCES referee_fouls_test.cpp LIBS legged_referee_core)
legged_add_unit_test(referee_orders_test SOURCES referee_orders_test.cpp LIBS legged_referee_core)
legged_add_unit_test(referee_kickoff_test SOURCES kickoff_test.cpp LIBS legged_referee_core)

add_subdirectory(tournament)
legged_add_unit_test(referee_robot_lost_test SOURCES referee_robot_lost_test.cpp LIBS legged_referee_core)
legged_add_unit_test(referee_journal_test SOURCES referee_journal_test.cpp LIBS legged_referee_journal)
legged_add_unit_test(referee_place_test SOURCES referee_place_test.cpp LIBS legged_referee_core)
legged_add_unit_test(referee_tick_gate_test SOURCES tick_gate_test.cpp LIBS legged_idl)
target_include_directories(referee_tick_gate_test PRIVATE ${CMAKE_SOURCE_DIR})
# The tournament referee's parts: its penalty kick on the engine, its files
# and its TournamentState sample.
legged_add_unit_test(referee_shootout_kick_test SOURCES app/tournament/shootout_kick_test.cpp LIBS legged_shootout_kick)
legged_add_unit_test(referee_tournament_state_msg_test SOURCES app/tournament/tournament_state_msg_test.cpp
  LIBS legged_tournament_files)
