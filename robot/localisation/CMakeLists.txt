# The robot's localisation libraries (seed report chapter 5, and the
# obstacle model of 9.2.4). Pure: no DDS, no clock; randomness from a
# passed-in RngStream.
#
#   legged_localiser            the Localiser interface, its observations and
#                               the field<->team frame conversion (localiser.h)
#   legged_seed_localiser       the seed's method (seed/)
#   legged_mcl_localiser        Monte Carlo localisation with sensor
#                               resetting (mcl/)
#   legged_localisation_models  the ball and obstacle models and the
#                               percepts-to-observations adapter that the
#                               world model runs beside either localiser
#   legged_localisers           all of the above
#
# The world models that use them (world_model.h, localised_world_model.h)
# belong to the brain and are built into legged_robot_core.
add_library(legged_localiser STATIC team_frame.cpp)
target_include_directories(legged_localiser PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_localiser PUBLIC legged_common)
legged_project_target(legged_localiser)

add_subdirectory(seed)
add_subdirectory(mcl)

# The ball model blends sightings with the seed's update arithmetic
# (seed/seed_update.h), whichever localiser runs.
add_library(legged_localisation_models STATIC ball_model.cpp obstacle_model.cpp percepts_adapter.cpp)
target_link_libraries(legged_localisation_models PUBLIC legged_localiser legged_seed_localiser)
legged_project_target(legged_localisation_models)

add_library(legged_localisers INTERFACE)
target_link_libraries(legged_localisers INTERFACE legged_localiser legged_seed_localiser legged_mcl_localiser
                      legged_localisation_models)
