# legged_mcl_localiser: Monte Carlo localisation with sensor resetting
# (particle_set.h, mcl_localiser.h), behind the Localiser interface
# (../localiser.h, legged_localiser).
add_library(legged_mcl_localiser STATIC particle_set.cpp mcl_localiser.cpp)
target_link_libraries(legged_mcl_localiser PUBLIC legged_localiser)
legged_project_target(legged_mcl_localiser)
