# legged_pwalk: the parameterised walk (seed section 6.2, appendix ParaWalk
# Documentation): parameters, locus, head, kick, PWalk, on the body and
# leg model of common/body (legged_body).
# Pure: no DDS, no clock.
add_library(legged_pwalk STATIC
  para_walk_params.cpp
  locus.cpp
  head_motion.cpp
  kick.cpp
  pwalk.cpp)
target_link_libraries(legged_pwalk PUBLIC legged_common legged_body)
legged_project_target(legged_pwalk)
