# Unit tests of the onboard vision core (legged_vision): colour table and
# its file, classification, blob formation against a flood-fill reference
# and against OpenCV's cv::connectedComponentsWithStats (an independent oracle).
include(${CMAKE_CURRENT_LIST_DIR}/find_opencv.cmake)

legged_add_unit_test(vision_tests
  SOURCES
    blob_former_test.cpp
    blob_oracle_test.cpp
    classifier_test.cpp
    colour_table_test.cpp
    label_images.cpp
  LIBS legged_vision)
target_link_libraries(vision_tests PRIVATE legged_vision_opencv)
