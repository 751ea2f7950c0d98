# Robot recognition (seed 4.3). legged_robot_rra holds the parts that do not
# need the fitted curve (the patch feature and the distance rules), so
# tools/robot_distance_fit can link them. The recognition itself
# (recognise_robots.cpp, robot_sanity_checks.cpp, fitted_robot_distance.cpp)
# uses the camera view of legged_robot_core and is listed there
# (robot/CMakeLists.txt).
add_library(legged_robot_rra STATIC uniform_patches.cpp robot_distance.cpp)
target_include_directories(legged_robot_rra PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_robot_rra PUBLIC legged_common)
legged_project_target(legged_robot_rra)
