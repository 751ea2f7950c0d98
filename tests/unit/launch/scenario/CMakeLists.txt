# The scenario runner's pure parts: the file format, the timeline, the conditions.
legged_add_unit_test(launch_scenario_tests SOURCES scenario_parse_test.cpp scenario_timeline_test.cpp
  LIBS legged_scenario_core)
