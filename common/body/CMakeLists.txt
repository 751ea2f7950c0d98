# legged_body: the ERS-110 body and leg model that the world (which moves a
# body by its joint angles) and the robot (whose PWalk plans paw paths
# and solves for the joints) both use: leg FK/IK and the body geometry
# with the ground-to-leg transform (GEOMETRY.md). Pure: no DDS, no clock.
add_library(legged_body STATIC leg_kinematics.cpp body_geometry.cpp)
target_include_directories(legged_body PUBLIC ${CMAKE_SOURCE_DIR})
legged_project_target(legged_body)
