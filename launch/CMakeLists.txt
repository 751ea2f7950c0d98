# legged: the user's entry point (launcher, and later tournament, ref,
# challenge and the eval tools).
add_library(legged_launch STATIC child_processes.cpp progress_line.cpp match_monitor.cpp match_command.cpp)
target_include_directories(legged_launch PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_launch PUBLIC legged_dds legged_common legged_referee_core nlohmann_json::nlohmann_json)
legged_project_target(legged_launch)

add_subdirectory(eval)

add_executable(legged main.cpp)
target_link_libraries(legged PRIVATE legged_launch legged_loc_eval_command)
legged_project_target(legged)
# The processes a match launches sit beside `legged`.
add_dependencies(legged worldsim referee robot)
