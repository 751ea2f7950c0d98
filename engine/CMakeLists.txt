# The lockstep of one match in one process (in_process_match.h): the
# world's, the referee's and the robots' parts of the tick function that the
# processes run over DDS, composed without the wire; and set pieces
# (session.h) with the referee's part replaced by the caller's script.
add_library(legged_engine STATIC in_process_match.cpp session.cpp robot_cycle.cpp)
target_include_directories(legged_engine PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_engine PUBLIC legged_worldsim_adapter legged_referee_adapter legged_robot_adapter
                      legged_teamcomm_dds)
legged_project_target(legged_engine)
