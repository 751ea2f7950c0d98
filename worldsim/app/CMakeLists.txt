# worldsim process: the thin DDS adapter around legged_worldsim_core.
add_executable(worldsim main.cpp world_node.cpp msg_convert.cpp)
target_link_libraries(worldsim PRIVATE legged_worldsim_core legged_dds)
target_include_directories(worldsim PRIVATE ${CMAKE_SOURCE_DIR})
legged_project_target(worldsim)
