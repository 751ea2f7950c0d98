# legged_worldsim_core: the pure world simulation (no DDS, no wall clock):
# Box2D physics of field, ball and bodies; the fast blob camera; the robots'
# non-camera sensors. worldsim/app/ is the DDS adapter around it.
add_library(legged_worldsim_core STATIC
  physics/world.cpp
  physics/field_bodies.cpp
  physics/leg_locomotion.cpp
  physics/leg_ball_contact.cpp
  camera/blob_camera.cpp
  camera/world_scene.cpp
  camera/scene_geometry.cpp
  camera/rasteriser.cpp
  camera/image_camera.cpp
  camera/image_palette.cpp
  sensors/robot_sensors.cpp)
# legged_body: the leg model (leg_fk, body geometry) that moves bodies by their legs.
target_link_libraries(legged_worldsim_core PUBLIC legged_common legged_body box2d::box2d)
legged_project_target(legged_worldsim_core)

add_subdirectory(journal)

add_subdirectory(app)
