# Evaluation tools behind `legged <tool>-eval` (DESIGN section 9): pure
# in-process harnesses over the world, robot and referee cores.
# legged_loc_eval: the localisation harness (loc_eval.h), also used by its
# unit test; legged_loc_eval_command: the CLI and report around it.
add_library(legged_loc_eval STATIC loc_eval.cpp)
target_include_directories(legged_loc_eval PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_loc_eval PUBLIC legged_sim_bridge legged_localisers legged_common)
legged_project_target(legged_loc_eval)

add_library(legged_loc_eval_command STATIC loc_eval_command.cpp)
target_link_libraries(legged_loc_eval_command PUBLIC legged_loc_eval nlohmann_json::nlohmann_json)
legged_project_target(legged_loc_eval_command)

# legged_walk_eval: the walk harness (bodies moved by their legs, PWalk).
add_library(legged_walk_eval STATIC walk_eval.cpp)
target_include_directories(legged_walk_eval PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_walk_eval PUBLIC legged_worldsim_core legged_pwalk legged_common)
legged_project_target(legged_walk_eval)

add_library(legged_walk_eval_command STATIC walk_eval_command.cpp)
target_link_libraries(legged_walk_eval_command PUBLIC legged_walk_eval nlohmann_json::nlohmann_json)
legged_project_target(legged_walk_eval_command)
