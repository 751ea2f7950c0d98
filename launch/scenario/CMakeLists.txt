# `legged scenario` (scenario_command.h): declarative scenario tests over a
# gated match. The parser, conditions, timeline and reports are pure; the
# probe and the driver are the DDS side; scenario_in_process drives an
# in-process match.
add_library(legged_scenario_core STATIC scenario_parse.cpp scenario_conditions.cpp scenario_timeline.cpp
  scenario_report.cpp)
target_include_directories(legged_scenario_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_scenario_core PUBLIC legged_launch legged_common nlohmann_json::nlohmann_json)
legged_project_target(legged_scenario_core)

add_library(legged_scenario_command STATIC scenario_probe.cpp scenario_driver.cpp scenario_in_process.cpp
  scenario_command.cpp)
target_link_libraries(legged_scenario_command PUBLIC legged_scenario_core legged_launch legged_dds)
legged_project_target(legged_scenario_command)
