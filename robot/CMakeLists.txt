# legged_robot_core: the robot's pure onboard stack (no DDS, no wall clock):
# perception -> localisation (world model) -> behaviour -> motion, chained by
# RobotBrain. robot/app adapts DDS samples to it.
add_library(legged_robot_core STATIC
  core/robot_brain.cpp
  core/team_config.cpp
  core/reaction_def.cpp
  perception/camera_view.cpp
  perception/perceive.cpp
  perception/sanity_checks.cpp
  perception/robots/recognise_robots.cpp
  perception/robots/robot_sanity_checks.cpp
  localisation/localisation_def.cpp
  localisation/world_model.cpp
  localisation/localised_world_model.cpp
  behaviour/behaviour_def.cpp
  behaviour/simple_behaviour_def.cpp
  behaviour/simple_behaviour.cpp
  behaviour/behaviour.cpp
  behaviour/seed_behaviour.cpp
  behaviour/skills/skill_context.cpp
  behaviour/skills/track_ball.cpp
  behaviour/skills/scan_for_ball.cpp
  behaviour/skills/get_behind_ball.cpp
  behaviour/skills/bunt_ball.cpp
  behaviour/skills/kick_ball.cpp
  behaviour/skills/dribble_ball.cpp
  behaviour/roles/field_regions.cpp
  behaviour/roles/role_common.cpp
  behaviour/roles/forward.cpp
  behaviour/roles/penalty_fence.cpp
  behaviour/roles/goalie.cpp
  behaviour/team/ball_call.cpp
  behaviour/team/team_report_fill.cpp
  behaviour/planning/convex_polygon.cpp
  behaviour/planning/field_margin.cpp
  behaviour/planning/obstacle_clusters.cpp
  behaviour/planning/path_wrap.cpp
  behaviour/planning/path_planner.cpp
  behaviour/planning/path_step.cpp
  behaviour/planning/ir_step_away.cpp
  behaviour/planning/world_obstacles.cpp
  behaviour/challenge/challenge_skill.cpp
  behaviour/challenge/striker_tree.cpp
  behaviour/challenge/challenge_params.cpp
  behaviour/challenge/challenge_skills.cpp
  behaviour/challenge/search_skills.cpp
  behaviour/challenge/ball_skills.cpp
  behaviour/challenge/approach_skills.cpp
  behaviour/challenge/pass_receiving.cpp
  behaviour/challenge/line_up.cpp
  behaviour/challenge/challenge_behaviour.cpp
  behaviour/challenge/obstacle_avoidance.cpp
  motion/team_walk_def.cpp
  motion/walk_profile.cpp
  motion/motion.cpp
  motion/pwalk_motion.cpp)
target_link_libraries(legged_robot_core PUBLIC legged_common legged_pwalk legged_vision legged_localisers
                      legged_robot_rra legged_teamcomm)
legged_project_target(legged_robot_core)

# The stage libraries.
foreach(stage localisation motion/pwalk vision perception/figure perception/robots)
  add_subdirectory(${stage})
endforeach()

add_subdirectory(app)
