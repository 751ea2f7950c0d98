# The tournament referee (`referee --tournament`, tournament_referee.h) and
# the penalty kick of its shoot-outs, played on the lockstep engine
# (shootout_kick.h): the referee process links the engine for these set
# pieces only (docs/architecture.md).
add_library(legged_shootout_kick STATIC shootout_kick.cpp)
target_include_directories(legged_shootout_kick PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_shootout_kick PUBLIC legged_tournament legged_engine)
legged_project_target(legged_shootout_kick)

# The tournament's files and its TournamentState sample (no DDS, no thread).
add_library(legged_tournament_files STATIC tournament_files.cpp tournament_state_msg.cpp)
target_include_directories(legged_tournament_files PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_tournament_files PUBLIC legged_tournament legged_tournament_idl nlohmann_json::nlohmann_json)
legged_project_target(legged_tournament_files)

add_library(legged_tournament_referee STATIC tournament_referee.cpp fixture_referee.cpp fixture_result.cpp)
target_include_directories(legged_tournament_referee PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_tournament_referee PUBLIC legged_referee_node legged_tournament_files legged_shootout_kick
                      legged_dds)
legged_project_target(legged_tournament_referee)
