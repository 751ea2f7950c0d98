# The robot distance curve visualDist = A [ln(B / avgPixels)]^C the robot recognises
# robots with (robot/perception/robots/robot_distance.h; this file's format:
# robot_distance_file.h): a_m = A in metres, b_px = B in pixels, c = C.
# Made by tools/robot_distance_fit with the build's default colour table; do not edit.
# To remake it, run in the source root after a build:
#   build/bin/robot_distance_fit --out configs/vision/robot_distance.yaml
# Least-squares fitted to 636 whole-in-view samples of 1500 rendered (seed 4300,
# 0.15..0.95 m to the robot's centre, noise 2): relative error RMS 0.1162, median 0.0957.
a_m: 0.019520764982434068
b_px: 22916.632156608892
c: 2.2389256524999999
