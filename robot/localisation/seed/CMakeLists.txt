# legged_localisers: the seed's localisation (seed/, report chapter 5 and
# the obstacle model of 9.2.4) and Monte Carlo localisation with sensor
# resetting (../mcl/), behind one Localiser interface (seed/localiser.h).
# Pure: no DDS, no clock; randomness from a passed-in RngStream.
add_library(legged_localisers STATIC
  team_frame.cpp
  seed_update.cpp
  triangulation.cpp
  seed_localiser.cpp
  ball_model.cpp
  obstacle_model.cpp
  percepts_adapter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../mcl/particle_set.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../mcl/mcl_localiser.cpp)
target_link_libraries(legged_localisers PUBLIC legged_common)
legged_project_target(legged_localisers)

# The brain's world models (robot/localisation/localised_world_model.h) sit in
# legged_robot_core, which then needs the localisers. Done here, where
# legged_localisers is defined (robot/CMakeLists.txt adds this folder after
# legged_robot_core), so the foundation's CMake file stays as it is.
target_sources(legged_robot_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../localised_world_model.cpp)
target_link_libraries(legged_robot_core PUBLIC legged_localisers)
