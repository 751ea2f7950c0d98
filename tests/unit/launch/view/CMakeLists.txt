# The view server (launch/view): bad requests over real sockets, the frame
# shape, the replay index.
legged_add_unit_test(launch_view_tests
  SOURCES raw_client.cpp view_server_test.cpp replay_frame_test.cpp latest_state_test.cpp
  LIBS legged_view)
