# robot process: the thin DDS adapter around legged_robot_core.
add_executable(robot main.cpp robot_node.cpp robot_msg.cpp)
target_link_libraries(robot PRIVATE legged_robot_core legged_dds)
target_include_directories(robot PRIVATE ${CMAKE_SOURCE_DIR})
legged_project_target(robot)
