# Unit tests of the robot's pure core (legged_robot_core).
add_library(legged_robot_test_support STATIC synthetic_camera.cpp)
target_link_libraries(legged_robot_test_support PUBLIC legged_common)
legged_project_target(legged_robot_test_support)

legged_add_unit_test(robot_perceive_test SOURCES perceive_test.cpp
  LIBS legged_robot_core legged_robot_test_support)
legged_add_unit_test(robot_perception_sanity_test SOURCES perception_sanity_test.cpp LIBS legged_robot_core)
legged_add_unit_test(robot_world_model_test SOURCES world_model_test.cpp LIBS legged_robot_core)
legged_add_unit_test(robot_simple_behaviour_test SOURCES simple_behaviour_test.cpp LIBS legged_robot_core)
legged_add_unit_test(robot_motion_test SOURCES motion_test.cpp LIBS legged_robot_core)
legged_add_unit_test(robot_brain_test SOURCES robot_brain_test.cpp
  LIBS legged_robot_core legged_robot_test_support)

foreach(stage localisation pwalk vision behaviour figure)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
legged_add_unit_test(robot_pwalk_motion_test SOURCES pwalk_motion_test.cpp LIBS legged_robot_core)
legged_add_unit_test(robot_recognition_test SOURCES perception/robot_recognition_test.cpp LIBS legged_robot_core)
legged_add_unit_test(robot_recognition_image_test SOURCES perception/robot_recognition_image_test.cpp
  LIBS legged_robot_core legged_worldsim_core)
add_dependencies(robot_recognition_image_test default_colour_table)
legged_add_unit_test(robot_goal_side_beacons_test SOURCES perception/goal_side_beacons_test.cpp LIBS legged_robot_core)
