# Optional OpenCV for the vision oracle test and benchmark comparison.
# Defines INTERFACE target legged_vision_opencv (with compile definition
# LEGGED_HAVE_OPENCV=1) when OpenCV core+imgproc are found; otherwise none,
# and the users compile without it (the oracle test skips itself).
#
# find_package(OpenCV) first. Debian ships OpenCVConfig.cmake only in the
# full libopencv-dev; with just libopencv-imgproc-dev installed the headers
# and libraries are there but the package config is not, so fall back to
# finding them directly. -DLEGGED_VISION_USE_OPENCV=OFF disables both.
include_guard(GLOBAL)
option(LEGGED_VISION_USE_OPENCV "Use OpenCV (if found) as the vision tests' oracle and benchmark baseline" ON)

if(LEGGED_VISION_USE_OPENCV AND NOT TARGET legged_vision_opencv)
  find_package(OpenCV QUIET COMPONENTS core imgproc)
  if(OpenCV_FOUND)
    add_library(legged_vision_opencv INTERFACE)
    target_link_libraries(legged_vision_opencv INTERFACE opencv_core opencv_imgproc)
  else()
    find_path(LEGGED_OPENCV_INCLUDE_DIR opencv2/imgproc.hpp PATH_SUFFIXES opencv4)
    find_library(LEGGED_OPENCV_CORE_LIBRARY opencv_core)
    find_library(LEGGED_OPENCV_IMGPROC_LIBRARY opencv_imgproc)
    if(LEGGED_OPENCV_INCLUDE_DIR AND LEGGED_OPENCV_CORE_LIBRARY AND LEGGED_OPENCV_IMGPROC_LIBRARY)
      add_library(legged_vision_opencv INTERFACE)
      target_include_directories(legged_vision_opencv SYSTEM INTERFACE ${LEGGED_OPENCV_INCLUDE_DIR})
      target_link_libraries(legged_vision_opencv INTERFACE ${LEGGED_OPENCV_IMGPROC_LIBRARY}
                            ${LEGGED_OPENCV_CORE_LIBRARY})
    endif()
  endif()
endif()

if(TARGET legged_vision_opencv)
  target_compile_definitions(legged_vision_opencv INTERFACE LEGGED_HAVE_OPENCV=1)
  message(STATUS "legged_vision: OpenCV found; oracle test and benchmark baseline enabled")
else()
  message(STATUS "legged_vision: OpenCV not found; the oracle test will skip itself")
endif()
