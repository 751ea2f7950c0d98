# Unit tests of the tournament core: config, draw, standings, shoot-out,
# the state machine, its JSON state and reports.
legged_add_unit_test(tournament_tests
  SOURCES
    draw_test.cpp
    render_test.cpp
    shootout_test.cpp
    standings_test.cpp
    tournament_def_test.cpp
    tournament_json_test.cpp
    tournament_test.cpp
  LIBS legged_tournament)
