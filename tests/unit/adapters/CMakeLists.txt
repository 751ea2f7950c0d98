legged_add_unit_test(adapter_tests
  SOURCES bad_samples_test.cpp
  LIBS legged_worldsim_adapter legged_robot_adapter legged_dds)
