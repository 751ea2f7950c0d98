# Evaluation tools behind `legged <tool>-eval` (DESIGN section 9): pure
# in-process harnesses over the world, robot and referee cores.
# legged_eval_targets: how every tool judges the targets it states.
add_library(legged_eval_targets STATIC target_sheet.cpp)
target_include_directories(legged_eval_targets PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_eval_targets PUBLIC nlohmann_json::nlohmann_json)
legged_project_target(legged_eval_targets)

# legged_loc_eval: the localisation harness (loc_eval.h), also used by its
# unit test; legged_loc_eval_command: the CLI and report around it.
add_library(legged_loc_eval STATIC loc_eval.cpp)
target_include_directories(legged_loc_eval PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_loc_eval PUBLIC legged_engine legged_localisers legged_common)
legged_project_target(legged_loc_eval)

add_library(legged_loc_eval_command STATIC loc_eval_command.cpp)
target_link_libraries(legged_loc_eval_command PUBLIC legged_command_configs legged_eval_targets legged_loc_eval nlohmann_json::nlohmann_json)
legged_project_target(legged_loc_eval_command)

# legged_walk_eval: the walk harness (bodies moved by their legs, PWalk).
add_library(legged_walk_eval STATIC walk_eval.cpp walk_calibration.cpp)
target_include_directories(legged_walk_eval PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_walk_eval PUBLIC legged_engine legged_worldsim_core legged_pwalk legged_common)
legged_project_target(legged_walk_eval)

add_library(legged_walk_eval_command STATIC walk_eval_command.cpp)
target_link_libraries(legged_walk_eval_command PUBLIC legged_command_configs legged_eval_targets legged_walk_eval nlohmann_json::nlohmann_json)
legged_project_target(legged_walk_eval_command)

# legged_walk_optimise: the walk search (walk_optimise.h, walk_optimise_es.h).
add_library(legged_walk_optimise STATIC walk_optimise.cpp walk_optimise_es.cpp)
target_include_directories(legged_walk_optimise PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_walk_optimise PUBLIC legged_walk_eval)
legged_project_target(legged_walk_optimise)

add_library(legged_walk_optimise_command STATIC walk_optimise_command.cpp)
target_link_libraries(legged_walk_optimise_command PUBLIC legged_command_configs legged_eval_targets legged_walk_optimise nlohmann_json::nlohmann_json)
legged_project_target(legged_walk_optimise_command)

# legged_match_eval: whole matches of the real system in one process
# (match_eval.h), observed on the lockstep engine.
add_library(legged_match_eval STATIC match_eval.cpp)
target_include_directories(legged_match_eval PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_match_eval PUBLIC legged_engine legged_common)
legged_project_target(legged_match_eval)

add_library(legged_match_eval_command STATIC match_eval_command.cpp)
target_link_libraries(legged_match_eval_command PUBLIC legged_command_configs legged_eval_targets legged_match_eval nlohmann_json::nlohmann_json)
legged_project_target(legged_match_eval_command)

# legged_vision_eval: the onboard vision on held-out rendered images
# (vision_eval.h); legged_vision_eval_command: `legged vision-eval`.
add_library(legged_vision_eval STATIC vision_eval.cpp)
target_include_directories(legged_vision_eval PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_vision_eval PUBLIC legged_robot_core legged_frame_tools legged_common)
legged_project_target(legged_vision_eval)

add_library(legged_vision_eval_command STATIC vision_eval_command.cpp)
target_link_libraries(legged_vision_eval_command PUBLIC legged_command_configs legged_eval_targets legged_vision_eval nlohmann_json::nlohmann_json)
legged_project_target(legged_vision_eval_command)

# legged_challenge_eval: the RoboCup 2000 challenges in one process
# (challenge_setup.h, challenge_eval.h); legged_challenge_command: `legged challenge`.
add_library(legged_challenge_eval STATIC challenge_setup.cpp challenge_eval.cpp)
target_include_directories(legged_challenge_eval PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_challenge_eval PUBLIC legged_engine legged_sim_bridge legged_common)
legged_project_target(legged_challenge_eval)

add_library(legged_challenge_command STATIC challenge_command.cpp)
target_link_libraries(legged_challenge_command PUBLIC legged_command_configs legged_eval_targets legged_challenge_eval nlohmann_json::nlohmann_json)
legged_project_target(legged_challenge_command)

# legged_shootout_eval: the penalty-kick table (shootout_eval.h) over the
# tournament's kick simulator; legged_shootout_eval_command: `legged shootout-eval`.
add_library(legged_shootout_eval STATIC shootout_eval.cpp)
target_include_directories(legged_shootout_eval PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_shootout_eval PUBLIC legged_shootout_kick)
legged_project_target(legged_shootout_eval)

add_library(legged_shootout_eval_command STATIC shootout_eval_command.cpp)
target_link_libraries(legged_shootout_eval_command PUBLIC legged_command_configs legged_eval_targets legged_shootout_eval nlohmann_json::nlohmann_json)
legged_project_target(legged_shootout_eval_command)

# legged_kick_eval: seeded kicks from the seed's set-up on the engine;
# legged_kick_eval_command: `legged kick-eval`.
add_library(legged_kick_eval STATIC kick_eval.cpp)
target_include_directories(legged_kick_eval PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_kick_eval PUBLIC legged_engine legged_pwalk legged_common)
legged_project_target(legged_kick_eval)

add_library(legged_kick_eval_command STATIC kick_eval_command.cpp)
target_link_libraries(legged_kick_eval_command PUBLIC legged_command_configs legged_eval_targets legged_kick_eval nlohmann_json::nlohmann_json)
legged_project_target(legged_kick_eval_command)
