# legged_matchlog: the match log's records and its two file formats (JSON
# lines and MCAP with zstd chunks), writers and readers. Pure: no DDS, no
# wall clock.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

add_library(legged_matchlog STATIC
  log_record.cpp
  log_writer.cpp
  log_reader.cpp
  jsonl_log.cpp
  mcap_writer.cpp
  mcap_reader.cpp
  record_schemas.cpp
  crc32.cpp
  zstd_codec.cpp)
target_include_directories(legged_matchlog PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_matchlog PUBLIC nlohmann_json::nlohmann_json PRIVATE PkgConfig::ZSTD)
legged_project_target(legged_matchlog)

# legged_matchlog_wire: the record bodies of wire samples (wire_bodies.h),
# for the referee's log and the live view alike.
add_library(legged_matchlog_wire STATIC wire_bodies.cpp)
target_include_directories(legged_matchlog_wire PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_matchlog_wire PUBLIC legged_idl legged_common nlohmann_json::nlohmann_json)
legged_project_target(legged_matchlog_wire)
