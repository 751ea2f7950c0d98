# legged_tournament: the pure tournament core (the draw, pools, standings,
# knockout bracket, penalty shoot-out, JSON state and reports). No DDS, no
# clock, no I/O but reading the tournament config.
add_library(legged_tournament STATIC
  draw.cpp
  render.cpp
  shootout.cpp
  standings.cpp
  tournament.cpp
  tournament_def.cpp
  tournament_json.cpp)
target_link_libraries(legged_tournament PUBLIC legged_common nlohmann_json::nlohmann_json)
legged_project_target(legged_tournament)
