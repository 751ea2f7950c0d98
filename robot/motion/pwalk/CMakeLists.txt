# legged_pwalk: the parameterised walk (seed section 6.2, appendix ParaWalk
# Documentation): parameters, leg kinematics, locus, head, kick, PWalk.
# Pure: no DDS, no clock.
add_library(legged_pwalk STATIC
  para_walk_params.cpp
  leg_kinematics.cpp
  body_geometry.cpp
  locus.cpp
  head_motion.cpp
  kick.cpp
  pwalk.cpp)
target_link_libraries(legged_pwalk PUBLIC legged_common)
legged_project_target(legged_pwalk)
