# legged_sim_bridge: robot brains against the world in one process, for the
# evaluation tools and the tournament's shoot-out kicks.
add_library(legged_sim_bridge STATIC brain_world_bridge.cpp)
target_include_directories(legged_sim_bridge PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_sim_bridge PUBLIC legged_worldsim_core legged_robot_core legged_common)
legged_project_target(legged_sim_bridge)
