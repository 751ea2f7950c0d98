# legged_vision: the robot's onboard vision core (seed chapter 3, 4.1):
# colour table (file format in colour_table_format.md), whole-image colour
# classification, one-pass blob formation. Pure: no DDS, no clock.
add_library(legged_vision STATIC
  blob_former.cpp
  classifier.cpp
  colour_table.cpp
  colour_table_file.cpp
  crc32.cpp)
target_link_libraries(legged_vision PUBLIC legged_common)
legged_project_target(legged_vision)
