# gazed_landmark_baseline: the baseline flat-track is measured against (dlib's 68-point
# landmarks + cv::solvePnP on a generic face). Its own target so dlib's headers stay here.
find_package(dlib 19.24 REQUIRED CONFIG)

add_library(gazed_landmark_baseline STATIC
  landmark_baseline.cc
  draw_landmarks.cc)
gazed_warnings(gazed_landmark_baseline)
# dlib's shape predictor is header code compiled here; -O2 does not vectorise its shape
# updates, -O3 does (tracking at 320x240: 5.6 -> 1.8 ms a frame), as in dlib's own builds.
target_compile_options(gazed_landmark_baseline PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-O3>)
target_include_directories(gazed_landmark_baseline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gazed_landmark_baseline
  PUBLIC gazed_headpose opencv_core
  PRIVATE dlib::dlib opencv_imgproc opencv_calib3d)
