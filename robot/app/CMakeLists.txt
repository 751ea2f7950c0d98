# robot process: the thin DDS adapter around legged_robot_core. The sample
# conversions are a library of their own so unit tests reach them.
add_library(legged_robot_adapter STATIC robot_msg.cpp robot_tick.cpp)
target_include_directories(legged_robot_adapter PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_robot_adapter PUBLIC legged_robot_core legged_idl)
legged_project_target(legged_robot_adapter)

add_executable(robot main.cpp robot_node.cpp)
target_link_libraries(robot PRIVATE legged_robot_adapter legged_frame_figure legged_dds legged_teamcomm_dds)
legged_project_target(robot)
# The robot loads the build's default colour table (image camera mode).
# (tools/CMakeLists.txt defines that target; CMake resolves it at generate time.)
add_dependencies(robot default_colour_table)
