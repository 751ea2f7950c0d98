legged_add_unit_test(tools_colour_trainer_test SOURCES colour_trainer_test.cpp
  LIBS legged_colour_trainer legged_frame_tools)
legged_add_unit_test(tools_robot_distance_fit_test SOURCES robot_distance_fit_test.cpp LIBS legged_robot_distance_fit)
# Its check of the committed curve fits with the build's default colour table.
add_dependencies(tools_robot_distance_fit_test default_colour_table)
