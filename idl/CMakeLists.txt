legged_add_idl_library(legged_idl
  ${CMAKE_CURRENT_SOURCE_DIR}/common_types.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/sensor.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/actuator.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/world.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/game.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/referee.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/team.idl
  ${CMAKE_CURRENT_SOURCE_DIR}/status.idl)

# The tournament's state (tournament.idl) is a library of its own: it
# includes nothing of the match topics, and only the tournament referee, its
# launcher and monitors use it.
legged_add_idl_library(legged_tournament_idl ${CMAKE_CURRENT_SOURCE_DIR}/tournament.idl)
