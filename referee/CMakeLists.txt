# referee: the pure game logic (rules/), the tournament (tournament/) and
# the DDS adapter (app/).
add_library(legged_referee_core STATIC
  rules/referee_core.cpp
  rules/referee_fouls.cpp
  rules/referee_orders.cpp
  rules/referee_place.cpp
  rules/result_summary.cpp
  rules/rules_def.cpp)
target_link_libraries(legged_referee_core PUBLIC legged_common)
legged_project_target(legged_referee_core)

add_subdirectory(tournament)

add_subdirectory(app)
