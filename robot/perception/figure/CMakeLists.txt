# legged_frame_figure: pictures of what a robot sees (seed Figure 7) for
# robot --dump and `legged view-frame`: camera image, classified image and
# recognised objects side by side, written as PNG (zlib).
find_package(ZLIB REQUIRED)
add_library(legged_frame_figure STATIC frame_dumper.cpp frame_figure.cpp png_writer.cpp)
target_link_libraries(legged_frame_figure PUBLIC legged_robot_core ZLIB::ZLIB)
legged_project_target(legged_frame_figure)
