# Unit tests (pure cores, fast, no DDS) and integration tests (real
# processes over DDS, wrapped in check-loopback-only).
include(GoogleTest)

# legged_add_unit_test(NAME SOURCES... LIBS libs...)
function(legged_add_unit_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  legged_project_target(${name})
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 30)
endfunction()

# Every integration and browser test runs inside the network rule's
# wrapper; without it a test fails at once (check_loopback_only.sh), it is
# never run unwrapped.
get_filename_component(_shared_check ${CMAKE_SOURCE_DIR}/../shared/tools/check-loopback-only ABSOLUTE)
set(LEGGED_LOOPBACK_CHECK ${_shared_check} CACHE FILEPATH "check-loopback-only, the wrapper of every integration test")
set(LEGGED_LOOPBACK_WRAP ${CMAKE_SOURCE_DIR}/tests/check_loopback_only.sh ${LEGGED_LOOPBACK_CHECK})

foreach(module common worldsim robot referee teamcomm engine launch adapters tools)
  add_subdirectory(unit/${module})
endforeach()
add_subdirectory(integration)
add_subdirectory(browser)  # the match view in headless Chromium (tests/browser)
