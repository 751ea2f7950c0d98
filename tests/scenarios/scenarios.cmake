# Every tests/scenarios/*.yaml is one ctest test, `legged scenario FILE`,
# wrapped in check-loopback-only like the integration suites (${_wrap},
# set by tests/integration/CMakeLists.txt, which includes this file). A
# failing scenario keeps its result and log in build/scenario-results/.
file(GLOB _legged_scenarios CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/scenarios/*.yaml)
foreach(_file ${_legged_scenarios})
  get_filename_component(_stem ${_file} NAME_WE)
  add_test(NAME scenario.${_stem}
           COMMAND ${_wrap} $<TARGET_FILE:legged> scenario ${_file} --out ${CMAKE_BINARY_DIR}/scenario-results
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(scenario.${_stem} PROPERTIES LABELS "integration;scenario" TIMEOUT 300 RUN_SERIAL TRUE)
endforeach()
