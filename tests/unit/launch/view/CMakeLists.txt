# The view server (launch/view): bad requests over real sockets, the frame
# shape, the replay index.
# legged_test_raw_client: the raw TCP client these tests and the secure
# view's integration test send their bytes with (raw_client.h).
add_library(legged_test_raw_client STATIC raw_client.cpp)
target_include_directories(legged_test_raw_client PUBLIC ${CMAKE_SOURCE_DIR})
legged_project_target(legged_test_raw_client)

legged_add_unit_test(launch_view_tests
  SOURCES view_server_test.cpp replay_frame_test.cpp latest_state_test.cpp
  LIBS legged_view legged_test_raw_client)
