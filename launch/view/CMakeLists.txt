# legged_view: the match view's server (civetweb), its live and replay data
# sources, and `legged view`. The page's files (web/) are copied into the
# build beside the executables (bin/view-web/), where the server finds them.
# Debian's civetweb CMake config also names the civetweb server binary (a
# package of its own), so the library and header are found directly.
find_library(LEGGED_CIVETWEB_LIB civetweb REQUIRED)
find_path(LEGGED_CIVETWEB_INCLUDE civetweb.h REQUIRED)
add_library(legged_view STATIC view_server.cpp client_session.cpp static_files.cpp frame_shape.cpp live_bodies.cpp
  latest_state.cpp live_source.cpp live_channel.cpp camera_view.cpp live_view.cpp replay_index.cpp
  replay_channel.cpp)
target_include_directories(legged_view PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(legged_view SYSTEM PRIVATE ${LEGGED_CIVETWEB_INCLUDE})
target_link_libraries(legged_view PUBLIC legged_command_configs legged_dds legged_matchlog legged_matchlog_wire legged_robot_adapter legged_frame_figure
  ${LEGGED_CIVETWEB_LIB} nlohmann_json::nlohmann_json)
legged_project_target(legged_view)

file(GLOB LEGGED_VIEW_WEB_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
set(LEGGED_VIEW_WEB_DIR ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/view-web)
set(_web_outputs)
foreach(f ${LEGGED_VIEW_WEB_FILES})
  get_filename_component(_name ${f} NAME)
  add_custom_command(OUTPUT ${LEGGED_VIEW_WEB_DIR}/${_name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${LEGGED_VIEW_WEB_DIR}/${_name}
    DEPENDS ${f} VERBATIM)
  list(APPEND _web_outputs ${LEGGED_VIEW_WEB_DIR}/${_name})
endforeach()
add_custom_target(legged_view_web ALL DEPENDS ${_web_outputs})
add_dependencies(legged_view legged_view_web)

# `legged view` (view_command.h).
add_library(legged_view_command STATIC view_command.cpp)
target_link_libraries(legged_view_command PUBLIC legged_view legged_launch)
legged_project_target(legged_view_command)
