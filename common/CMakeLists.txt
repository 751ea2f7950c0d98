# legged_common: pure shared libraries (no DDS): geometry, field model,
# configuration loading, RNG streams. matchlog/ (legged_matchlog) is the
# match log's library.
add_library(legged_common STATIC
  config/config_reader.cpp
  config/config_paths.cpp
  config/robot_model.cpp
  field/field_model.cpp
  field/kickoff.cpp
  journal/journal.cpp)
target_include_directories(legged_common PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_common PUBLIC yaml-cpp)
legged_project_target(legged_common)

add_subdirectory(body)
add_subdirectory(dds)
add_subdirectory(matchlog)
