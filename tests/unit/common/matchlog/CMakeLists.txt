# The match log's writers and readers (common/matchlog), and the MCAP
# reference-reader test: @mcap/core (npm, installed by ./run test into
# build/tests/node/mcap) reads logs written by our writer and checks every
# record (tests/node/mcap/check_mcap.mjs).
legged_add_unit_test(common_matchlog_test
  SOURCES log_round_trip_test.cpp mcap_damage_test.cpp
  LIBS legged_matchlog)
target_include_directories(common_matchlog_test PRIVATE ${CMAKE_SOURCE_DIR})

add_executable(matchlog_write_fixture_logs write_fixture_logs.cpp)
target_link_libraries(matchlog_write_fixture_logs PRIVATE legged_matchlog)
target_include_directories(matchlog_write_fixture_logs PRIVATE ${CMAKE_SOURCE_DIR})
legged_project_target(matchlog_write_fixture_logs)

# The script runs beside the node_modules that ./run installs.
set(LEGGED_MCAP_NODE_DIR ${CMAKE_BINARY_DIR}/tests/node/mcap)
configure_file(${CMAKE_SOURCE_DIR}/tests/node/mcap/check_mcap.mjs ${LEGGED_MCAP_NODE_DIR}/check_mcap.mjs COPYONLY)
find_program(LEGGED_NODE node)
if(NOT LEGGED_NODE)
  # Not installed at configure time: the tests below are defined all the
  # same and fail when run without node (./run test installs nodejs).
  set(LEGGED_NODE node)
endif()
add_test(NAME McapReferenceReader.ReadsEveryRecordOurWriterWrote
         COMMAND ${LEGGED_NODE} ${LEGGED_MCAP_NODE_DIR}/check_mcap.mjs
                 --writer $<TARGET_FILE:matchlog_write_fixture_logs>
                 --out ${CMAKE_CURRENT_BINARY_DIR}/mcap_fixture)
set_tests_properties(McapReferenceReader.ReadsEveryRecordOurWriterWrote PROPERTIES LABELS unit TIMEOUT 120)

# A real match's log: an in-process match played without a log, with .mcap
# and with .jsonl has one truth_hash, and @mcap/core reads the MCAP log as
# the same records as the JSON lines (beliefs at least 5 a second included).
add_test(NAME McapReferenceReader.ReadsAnInProcessMatchsLog
         COMMAND ${LEGGED_NODE} ${LEGGED_MCAP_NODE_DIR}/check_mcap.mjs
                 --legged $<TARGET_FILE:legged> --out ${CMAKE_CURRENT_BINARY_DIR}/mcap_match)
set_tests_properties(McapReferenceReader.ReadsAnInProcessMatchsLog PROPERTIES LABELS unit TIMEOUT 300)

legged_add_unit_test(common_matchlog_wire_test SOURCES wire_bodies_test.cpp LIBS legged_matchlog_wire)
