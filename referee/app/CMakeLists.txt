# referee process: the thin DDS adapter around legged_referee_core.
add_executable(referee main.cpp referee_node.cpp match_record.cpp game_state_publisher.cpp referee_journal.cpp)
target_link_libraries(referee PRIVATE legged_referee_core legged_dds nlohmann_json::nlohmann_json)
target_include_directories(referee PRIVATE ${CMAKE_SOURCE_DIR})
legged_project_target(referee)
