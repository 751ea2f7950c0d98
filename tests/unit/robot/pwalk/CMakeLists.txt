# Unit tests of the PWalk core (legged_pwalk).
legged_add_unit_test(pwalk_tests
  SOURCES
    para_walk_params_test.cpp
    locus_test.cpp
    pwalk_test.cpp
  LIBS legged_pwalk)
