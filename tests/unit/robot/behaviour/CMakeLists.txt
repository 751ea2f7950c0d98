# Unit tests of the seed's behaviour (robot/behaviour/): skills, roles, the ball call.
legged_add_unit_test(robot_behaviour_skills_test SOURCES skills_test.cpp skill_test.cpp LIBS legged_robot_core)
legged_add_unit_test(robot_behaviour_roles_test SOURCES roles_test.cpp penalty_fence_test.cpp team_report_fill_test.cpp
  LIBS legged_robot_core legged_teamcomm)
legged_add_unit_test(robot_behaviour_config_test SOURCES behaviour_config_test.cpp LIBS legged_robot_core)
legged_add_unit_test(robot_behaviour_planning_test
  SOURCES planning_geometry_test.cpp planning_planner_test.cpp planning_property_test.cpp planning_step_test.cpp
  LIBS legged_robot_core)
# The challenge behaviour (robot/behaviour/challenge/): Program 2's tree and its skills.
legged_add_unit_test(robot_behaviour_challenge_test SOURCES challenge_tree_test.cpp challenge_skills_test.cpp
  challenge_collaboration_test.cpp
  LIBS legged_robot_core)
# The obstacles challenge's additions (robot/behaviour/challenge/obstacle_avoidance.h).
legged_add_unit_test(robot_behaviour_obstacle_avoidance_test SOURCES obstacle_avoidance_test.cpp LIBS legged_robot_core)
