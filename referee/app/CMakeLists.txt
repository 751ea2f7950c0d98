# referee process: the thin DDS adapter around legged_referee_core.
# The journal's record codec is a library of its own so that it is unit
# tested without DDS.
add_library(legged_referee_journal STATIC referee_journal.cpp)
target_link_libraries(legged_referee_journal PUBLIC legged_referee_core legged_idl legged_common)
target_include_directories(legged_referee_journal PUBLIC ${CMAKE_SOURCE_DIR})
legged_project_target(legged_referee_journal)

# The referee's part of the lockstep tick and its sample conversions, without
# DDS: the referee process and the in-process match (engine/) share it.
add_library(legged_referee_adapter STATIC referee_tick.cpp referee_msg.cpp match_record.cpp game_state_publisher.cpp)
target_link_libraries(legged_referee_adapter PUBLIC legged_referee_core legged_idl legged_common legged_matchlog
                      legged_matchlog_wire
                      nlohmann_json::nlohmann_json)
target_include_directories(legged_referee_adapter PUBLIC ${CMAKE_SOURCE_DIR})
legged_project_target(legged_referee_adapter)

# The match referee over DDS (referee_node.h): the referee process runs one,
# the tournament referee one per match in play.
add_library(legged_referee_node STATIC referee_node.cpp)
target_include_directories(legged_referee_node PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_referee_node PUBLIC legged_referee_adapter legged_referee_journal legged_dds)
legged_project_target(legged_referee_node)

add_subdirectory(tournament)

add_executable(referee main.cpp)
target_link_libraries(referee PRIVATE legged_referee_node legged_tournament_referee)
target_include_directories(referee PRIVATE ${CMAKE_SOURCE_DIR})
legged_project_target(referee)
