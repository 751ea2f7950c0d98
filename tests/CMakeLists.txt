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

foreach(module common worldsim robot referee teamcomm engine launch adapters tools)
  add_subdirectory(unit/${module})
endforeach()
add_subdirectory(integration)
add_subdirectory(browser)  # the match view in headless Chromium (tests/browser)
