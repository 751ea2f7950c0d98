# legged_worldsim_core: the pure world simulation (no DDS, no wall clock):
# Box2D physics of field, ball and bodies; the fast blob camera; the robots'
# non-camera sensors. worldsim/app/ is the DDS adapter around it.
add_library(legged_worldsim_core STATIC
  physics/world.cpp
  physics/field_bodies.cpp
  camera/blob_camera.cpp
  camera/scene_geometry.cpp
  camera/rasteriser.cpp
  sensors/robot_sensors.cpp)
target_link_libraries(legged_worldsim_core PUBLIC legged_common box2d::box2d)
legged_project_target(legged_worldsim_core)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt)
  add_subdirectory(app)
endif()
