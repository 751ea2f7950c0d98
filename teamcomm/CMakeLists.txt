# teamcomm: team messages. legged_teamcomm is the pure delivery policy (no
# DDS): mailbox, refusal log, delivery digest. legged_teamcomm_dds adapts
# msg::TeamMessage to it and is the robot's link on its team's topic.
add_library(legged_teamcomm STATIC teamcomm_def.cpp team_mailbox.cpp refusal_log.cpp delivery_digest.cpp)
target_include_directories(legged_teamcomm PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_teamcomm PUBLIC legged_common)
legged_project_target(legged_teamcomm)

add_library(legged_teamcomm_dds STATIC dds/team_msg.cpp dds/team_channel.cpp)
target_link_libraries(legged_teamcomm_dds PUBLIC legged_teamcomm legged_dds legged_idl)
legged_project_target(legged_teamcomm_dds)
