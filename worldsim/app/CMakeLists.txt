# worldsim process: the thin DDS adapter around legged_worldsim_core. The
# sample conversions are a library of their own so unit tests reach them.
add_library(legged_worldsim_adapter STATIC msg_convert.cpp sensor_frames.cpp)
target_include_directories(legged_worldsim_adapter PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_worldsim_adapter PUBLIC legged_worldsim_core legged_worldsim_journal legged_idl)
legged_project_target(legged_worldsim_adapter)

add_executable(worldsim main.cpp world_node.cpp node_journal.cpp)
target_link_libraries(worldsim PRIVATE legged_worldsim_adapter legged_dds)
legged_project_target(worldsim)
