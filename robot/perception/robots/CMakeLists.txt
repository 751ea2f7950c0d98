# Robot recognition (seed 4.3). legged_robot_rra holds the parts that do not
# need the fitted curve (the patch feature and the distance rules), so
# tools/robot_distance_fit can link them; the recognition itself joins
# legged_robot_core with the curve the build fitted
# (${CMAKE_BINARY_DIR}/robot_distance_fit/robot_distance_fit.generated.h,
# made by tools/CMakeLists.txt's robot_distance_fit_header target).
add_library(legged_robot_rra STATIC uniform_patches.cpp robot_distance.cpp)
target_include_directories(legged_robot_rra PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_robot_rra PUBLIC legged_common)
legged_project_target(legged_robot_rra)

target_sources(legged_robot_core PRIVATE recognise_robots.cpp robot_sanity_checks.cpp fitted_robot_distance.cpp)
target_link_libraries(legged_robot_core PUBLIC legged_robot_rra)
target_include_directories(legged_robot_core PRIVATE ${CMAKE_BINARY_DIR}/robot_distance_fit)
add_dependencies(legged_robot_core robot_distance_fit_header)
