# legged_dds: the DDS glue every process adapter uses (participants from the
# XML profiles, typed readers/writers, shutdown on signals, DDS-Security).
find_package(OpenSSL REQUIRED)
add_library(legged_dds STATIC dds_context.cpp shutdown.cpp security_identity.cpp security_settings.cpp
  security_check.cpp)
target_include_directories(legged_dds PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_dds PUBLIC legged_idl legged_common fastrtps fastcdr OpenSSL::Crypto)
legged_project_target(legged_dds)
