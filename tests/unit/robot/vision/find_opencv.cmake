# OpenCV (core, imgproc): the independent oracle of the blob-formation test
# and the vision benchmark's baseline. Required: ./run installs
# libopencv-imgproc-dev, and a build without it would drop the oracle.
# Defines the INTERFACE target legged_vision_opencv.
#
# find_package(OpenCV) first. Debian ships OpenCVConfig.cmake only in the
# full libopencv-dev; with just libopencv-imgproc-dev installed the headers
# and libraries are there but the package config is not, so fall back to
# finding them directly.
include_guard(GLOBAL)

find_package(OpenCV QUIET COMPONENTS core imgproc)
add_library(legged_vision_opencv INTERFACE)
if(OpenCV_FOUND)
  target_link_libraries(legged_vision_opencv INTERFACE opencv_core opencv_imgproc)
else()
  find_path(LEGGED_OPENCV_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4)
  find_library(LEGGED_OPENCV_CORE_LIBRARY opencv_core)
  find_library(LEGGED_OPENCV_IMGPROC_LIBRARY opencv_imgproc)
  if(NOT LEGGED_OPENCV_INCLUDE_DIR OR NOT LEGGED_OPENCV_CORE_LIBRARY OR NOT LEGGED_OPENCV_IMGPROC_LIBRARY)
    message(FATAL_ERROR "OpenCV core and imgproc not found (the blob oracle test needs them): "
                        "install libopencv-imgproc-dev, or run ./run build, which does")
  endif()
  target_include_directories(legged_vision_opencv SYSTEM INTERFACE ${LEGGED_OPENCV_INCLUDE_DIR})
  target_link_libraries(legged_vision_opencv INTERFACE ${LEGGED_OPENCV_IMGPROC_LIBRARY} ${LEGGED_OPENCV_CORE_LIBRARY})
endif()
