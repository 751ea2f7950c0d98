# legged: the user's entry point (launcher, and later tournament, ref,
# challenge and the eval tools).
# One loader of the configs/ directory for every subcommand (command_configs.h).
add_library(legged_command_configs STATIC command_configs.cpp)
target_include_directories(legged_command_configs PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_command_configs PUBLIC legged_robot_core legged_referee_core legged_common)
legged_project_target(legged_command_configs)

add_library(legged_launch STATIC child_processes.cpp progress_line.cpp match_monitor.cpp match_command.cpp
  fault_schedule.cpp restart_policy.cpp match_result.cpp supervisor.cpp in_process_match.cpp)
target_include_directories(legged_launch PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_launch PUBLIC legged_command_configs legged_dds legged_common legged_matchlog legged_referee_core legged_engine
                      nlohmann_json::nlohmann_json)
target_link_libraries(legged_launch PUBLIC legged_view)  # legged match --view (view/live_view.h)
legged_project_target(legged_launch)

add_subdirectory(sim)

add_subdirectory(eval)

# `legged tournament` (tournament_command.h): starts the tournament referee
# and the world and robots of every match it schedules; --view its page.
add_library(legged_tournament_command STATIC tournament_command.cpp tournament/tournament_progress.cpp
  tournament/tournament_watch.cpp tournament/fixture_processes.cpp tournament/tournament_page.cpp)
target_link_libraries(legged_tournament_command PUBLIC legged_launch legged_tournament_files legged_view)
legged_project_target(legged_tournament_command)

# `legged ref` (ref_command.h): inject a referee command over DDS.
add_library(legged_ref_command STATIC ref_command.cpp)
target_link_libraries(legged_ref_command PUBLIC legged_launch)
legged_project_target(legged_ref_command)

add_subdirectory(scenario)

add_subdirectory(view)

# `legged view-frame` (frame/view_frame_command.h): one Figure-7 PNG.
add_library(legged_view_frame_command STATIC frame/view_frame_command.cpp)
target_link_libraries(legged_view_frame_command PUBLIC legged_command_configs legged_frame_tools legged_frame_figure)
legged_project_target(legged_view_frame_command)

add_executable(legged main.cpp)
target_link_libraries(legged PRIVATE legged_scenario_command)
target_link_libraries(legged PRIVATE legged_ref_command)
target_link_libraries(legged PRIVATE legged_launch legged_loc_eval_command legged_walk_eval_command
  legged_walk_optimise_command)
target_link_libraries(legged PRIVATE legged_tournament_command)
target_link_libraries(legged PRIVATE legged_view_command)
target_link_libraries(legged PRIVATE legged_match_eval_command)
target_link_libraries(legged PRIVATE legged_challenge_command legged_shootout_eval_command legged_kick_eval_command)
target_link_libraries(legged PRIVATE legged_vision_eval_command legged_view_frame_command)
legged_project_target(legged)
# The processes a match launches sit beside `legged`.
add_dependencies(legged worldsim referee robot default_colour_table)

# `legged keys init` (keys/keys_command.h): the DDS-Security keys and documents.
find_package(OpenSSL REQUIRED)
add_library(legged_keys_command STATIC keys/keys_command.cpp keys/security_policy.cpp keys/security_documents.cpp
  keys/pki.cpp)
target_include_directories(legged_keys_command PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_keys_command PUBLIC legged_command_configs legged_dds legged_common OpenSSL::Crypto)
legged_project_target(legged_keys_command)
target_link_libraries(legged PRIVATE legged_keys_command)
