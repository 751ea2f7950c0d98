# Offline tools: labelled frame rendering and the colour-table trainer
# (docs/vision.md). The default colour table is made here at build time
# from frames rendered with a fixed seed; it is not committed.
add_library(legged_frame_tools STATIC
  frames/frame_set.cpp
  frames/scene_sampler.cpp
  frames/render_set.cpp)
target_include_directories(legged_frame_tools PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(legged_frame_tools PUBLIC legged_worldsim_core nlohmann_json::nlohmann_json)
legged_project_target(legged_frame_tools)

add_library(legged_colour_trainer STATIC colour_trainer/trainer.cpp)
target_link_libraries(legged_colour_trainer PUBLIC legged_vision)
legged_project_target(legged_colour_trainer)

add_executable(render_frames render_frames/main.cpp)
target_link_libraries(render_frames PRIVATE legged_frame_tools)
legged_project_target(render_frames)

add_executable(colour_trainer colour_trainer/main.cpp)
target_link_libraries(colour_trainer PRIVATE legged_colour_trainer legged_frame_tools)
legged_project_target(colour_trainer)

# The default table: 300 frames of seed 2000 at full light only (as the
# seed trained its table), trained with the default parameters and each
# colour region grown toward dimmer light (--grow-light: docs/vision.md,
# "Growing the colour regions toward poorer light"). Deterministic.
set(LEGGED_COLOUR_DIR ${CMAKE_BINARY_DIR}/colour)
set(LEGGED_DEFAULT_FRAMES ${LEGGED_COLOUR_DIR}/default_frames)
add_custom_command(
  OUTPUT ${LEGGED_DEFAULT_FRAMES}/index.json
  COMMAND render_frames --dump-frames ${LEGGED_DEFAULT_FRAMES} --frames 300 --seed 2000
          --lighting 1.0 --config-dir ${CMAKE_SOURCE_DIR}/configs
  DEPENDS render_frames ${CMAKE_SOURCE_DIR}/configs/field.yaml ${CMAKE_SOURCE_DIR}/configs/robot.yaml
  COMMENT "Rendering the default colour table's training frames"
  VERBATIM)
add_custom_command(
  OUTPUT ${LEGGED_COLOUR_DIR}/default.lct
  COMMAND colour_trainer --frames ${LEGGED_DEFAULT_FRAMES} --out ${LEGGED_COLOUR_DIR}/default.lct
          --grow-light 0.85,0.7,0.55,0.4,0.3
  DEPENDS colour_trainer ${LEGGED_DEFAULT_FRAMES}/index.json
  COMMENT "Training the default colour table (colour/default.lct)"
  VERBATIM)
add_custom_target(default_colour_table ALL DEPENDS ${LEGGED_COLOUR_DIR}/default.lct)

# The robot distance curve (seed 4.3.2): robot_distance_fit renders robots at
# known distances (seed 4300), classifies them with the default table and
# least-squares fits A, B, C into the data file the robot loads at run time,
# configs/vision/robot_distance.yaml (committed; nothing in the robot's
# build runs this tool). Deterministic. The robot_distance_curve target
# remakes the committed file (run it by hand after the default table or the
# rendering changed; tools_robot_distance_fit_test says when it must be).
add_library(legged_robot_distance_fit STATIC robot_distance_fit/curve_fit.cpp robot_distance_fit/robot_samples.cpp
            robot_distance_fit/curve_file.cpp)
target_link_libraries(legged_robot_distance_fit PUBLIC legged_robot_rra legged_vision legged_worldsim_core)
legged_project_target(legged_robot_distance_fit)

add_executable(robot_distance_fit robot_distance_fit/main.cpp)
target_link_libraries(robot_distance_fit PRIVATE legged_robot_distance_fit nlohmann_json::nlohmann_json)
legged_project_target(robot_distance_fit)

add_custom_target(robot_distance_curve
  COMMAND robot_distance_fit --out configs/vision/robot_distance.yaml
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "Remaking configs/vision/robot_distance.yaml (the committed robot distance curve)"
  VERBATIM)
add_dependencies(robot_distance_curve robot_distance_fit default_colour_table)

