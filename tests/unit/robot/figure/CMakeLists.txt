# robot/perception/figure: PNG writer and the Figure-7 frame pictures.
legged_add_unit_test(frame_figure_test SOURCES frame_figure_test.cpp LIBS legged_frame_figure)
