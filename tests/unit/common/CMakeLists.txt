legged_add_unit_test(common_tests
  SOURCES config_reader_test.cpp field_model_test.cpp rng_test.cpp geometry_test.cpp configs_test.cpp
          journal_test.cpp statistics_test.cpp
  LIBS legged_common)
legged_add_unit_test(common_referee_event_type_test SOURCES referee_event_type_test.cpp LIBS legged_common)
legged_add_unit_test(common_body_test SOURCES body/leg_kinematics_test.cpp LIBS legged_body legged_common)
add_subdirectory(matchlog)
