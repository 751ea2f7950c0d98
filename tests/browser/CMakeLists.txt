# The match view's browser tests (docs/viewer.md): Debian's chromium,
# headless, driven by puppeteer-core (package.json here, installed with
# `npm ci` into this directory's build folder by ./run test), against the
# live view of a real match over DDS and against a replay. Each is a ctest
# test labelled integration, wrapped like the integration suites in
# ../shared/tools/check-loopback-only, so a packet that leaves loopback
# (the browser's included) fails it; where it may, each runs in a network
# namespace with loopback only (loopback_only_netns.sh).
find_program(LEGGED_NODE node)
find_program(LEGGED_CHROMIUM chromium)
if(NOT LEGGED_NODE OR NOT LEGGED_CHROMIUM)
  message(STATUS "browser tests: node or chromium not found; ./run test installs them")
  set(LEGGED_NODE node)
  set(LEGGED_CHROMIUM /usr/bin/chromium)
endif()
foreach(suite Replay Live)
  string(TOLOWER ${suite} _script)
  add_test(NAME browser.${suite}
           COMMAND ${LEGGED_LOOPBACK_WRAP} ${CMAKE_CURRENT_SOURCE_DIR}/loopback_only_netns.sh ${LEGGED_NODE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/${_script}_test.js
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(browser.${suite} PROPERTIES LABELS integration TIMEOUT 180 RUN_SERIAL TRUE
    ENVIRONMENT "LEGGED_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};LEGGED_SOURCE_DIR=${CMAKE_SOURCE_DIR};LEGGED_BROWSER_NODE_MODULES=${CMAKE_CURRENT_BINARY_DIR}/node_modules;LEGGED_CHROMIUM=${LEGGED_CHROMIUM};LEGGED_TEST_OUT=${CMAKE_CURRENT_BINARY_DIR}/out")
endforeach()
