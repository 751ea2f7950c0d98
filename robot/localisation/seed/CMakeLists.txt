# legged_seed_localiser: the seed's localisation (report chapter 5): its
# update arithmetic, two-landmark triangulation and SeedLocaliser, behind
# the Localiser interface (../localiser.h, legged_localiser).
add_library(legged_seed_localiser STATIC seed_update.cpp triangulation.cpp seed_localiser.cpp)
target_link_libraries(legged_seed_localiser PUBLIC legged_localiser)
legged_project_target(legged_seed_localiser)
