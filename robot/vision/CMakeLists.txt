# legged_vision: the robot's onboard vision core (seed chapter 3, 4.1):
# colour table (file format in colour_table_format.md), whole-image colour
# classification, one-pass blob formation, the two together per frame, and
# the default table's location. Pure: no DDS, no clock.
add_library(legged_vision STATIC
  blob_former.cpp
  classifier.cpp
  colour_table.cpp
  colour_table_file.cpp
  crc32.cpp
  default_colour_table.cpp
  frame_vision.cpp)
target_link_libraries(legged_vision PUBLIC legged_common)
# The table tools/CMakeLists.txt makes at build time (default_colour_table).
target_compile_definitions(legged_vision PRIVATE LEGGED_DEFAULT_COLOUR_TABLE="${CMAKE_BINARY_DIR}/colour/default.lct")
legged_project_target(legged_vision)
