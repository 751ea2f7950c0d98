# Integration tests: the real processes (legged, worldsim, referee, robot)
# over real DDS. Each suite runs as its own ctest test wrapped in
# shared/tools/check-loopback-only, so a packet that leaves loopback fails it.
add_executable(integration_tests
  process_runner.cpp
  match_test.cpp
  determinism_test.cpp
  lifecycle_test.cpp
  bad_input_test.cpp
  ref_command_test.cpp
  tournament_test.cpp
  teamcomm_test.cpp
  vision_test.cpp
  dds_lock_order_test.cpp
  fault_tolerance_test.cpp
  scenario_test.cpp
  one_engine_test.cpp
  match_log_test.cpp)
target_link_libraries(integration_tests PRIVATE GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json
  legged_dds  # teamcomm_test injects TeamMessages itself
  legged_tournament_idl  # tournament_test reads TournamentState
  legged_matchlog)  # match_log_test reads the log
target_include_directories(integration_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(integration_tests PRIVATE LEGGED_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
legged_project_target(integration_tests)
add_dependencies(integration_tests legged worldsim referee robot)

set(_wrap ${LEGGED_LOOPBACK_WRAP})

include(${CMAKE_SOURCE_DIR}/tests/scenarios/scenarios.cmake)  # one test per tests/scenarios/*.yaml

foreach(suite DdsGlue ShortMatch Determinism Lifecycle BadInput RefCommand Tournament Teamcomm Vision FaultTolerance Scenario OneEngine MatchLog)
  add_test(NAME integration.${suite}
           COMMAND ${_wrap} $<TARGET_FILE:integration_tests> --gtest_filter=${suite}.*
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(integration.${suite} PROPERTIES LABELS integration TIMEOUT 600 RUN_SERIAL TRUE)
endforeach()

# DDS-Security (docs/security.md): credentials refused at start, and
# intruders (security_probe) that neither steer nor read a secure match.
add_executable(security_probe security_probe.cpp)
target_link_libraries(security_probe PRIVATE legged_dds)
legged_project_target(security_probe)
target_sources(integration_tests PRIVATE security_start_test.cpp security_attack_test.cpp netns_lan.cpp
  multi_host_test.cpp secure_view_test.cpp)
target_link_libraries(integration_tests PRIVATE legged_test_raw_client)
target_compile_definitions(integration_tests PRIVATE LEGGED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(integration_tests security_probe)
foreach(suite SecurityStart SecurityAttacks SecurityView MultiHost)
  add_test(NAME integration.${suite}
           COMMAND ${_wrap} $<TARGET_FILE:integration_tests> --gtest_filter=${suite}.*
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(integration.${suite} PROPERTIES LABELS integration TIMEOUT 600 RUN_SERIAL TRUE)
endforeach()
