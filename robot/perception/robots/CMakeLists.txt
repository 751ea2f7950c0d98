# Robot recognition (seed 4.3). legged_robot_rra holds the parts that do not
# need the camera view (the patch feature, the distance rules and the
# distance curve's file), so tools/robot_distance_fit can link them. The
# recognition itself (recognise_robots.cpp, robot_sanity_checks.cpp) uses
# the camera view of legged_robot_core and is listed there
# (robot/CMakeLists.txt).
add_library(legged_robot_rra STATIC uniform_patches.cpp robot_distance.cpp robot_distance_file.cpp)
target_include_directories(legged_robot_rra PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_robot_rra PUBLIC legged_common)
legged_project_target(legged_robot_rra)
