# gazed_tracking: attention, tracker, gaze controller, kinematics, egomap (thesis 8.1-8.6).
# Depends on OpenCV, Eigen and SQLite only: no service, middleware or simulator headers.
add_library(gazed_tracking STATIC
  arm_geometry.cc
  attention.cc
  colour_histogram.cc
  egomap.cc
  feature_maps.cc
  controller_mirror.cc
  gaze_controller.cc
  gaze_geometry.cc
  gaze_link.cc
  gaze_loop.cc
  habituation.cc
  head_geometry.cc
  minimum_jerk.cc
  stereo_point.cc
  tracker.cc)
gazed_warnings(gazed_tracking)
target_include_directories(gazed_tracking PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gazed_tracking
  PUBLIC gazed_common opencv_core opencv_imgproc opencv_video opencv_objdetect Eigen3::Eigen SQLite::SQLite3)
