# legged_worldsim_journal: the world's journal (worldsim --journal/--resume):
# the tick inputs as plain values and the one apply_tick() that the live
# loop and the replay share, the record codec, the writer and the replay.
# Pure: no DDS, no wall clock.
add_library(legged_worldsim_journal STATIC tick_inputs.cpp tick_record.cpp world_journal.cpp)
target_include_directories(legged_worldsim_journal PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_worldsim_journal PUBLIC legged_worldsim_core legged_common)
legged_project_target(legged_worldsim_journal)
