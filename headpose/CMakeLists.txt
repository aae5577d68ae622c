# gazed_headpose: flat-track head pose (thesis 8.7), the head-pose dataset layout and
# its evaluation. Images in, poses out: no service, gRPC or DDS here.
add_library(gazed_headpose STATIC
  head_pose.cc
  bu_dataset.cc
  pose_evaluation.cc
  similarity.cc
  camera_motion.cc
  two_layer_model.cc
  head_outline.cc
  skin_model.cc
  eye_paths.cc
  face_cascade.cc
  orientation_hold.cc
  frontal_detector.cc
  tracker_mesh.cc
  parallel_region.cc
  ellipsoid_pose.cc
  flat_track.cc
  draw_flat_track.cc)
gazed_warnings(gazed_headpose)
target_include_directories(gazed_headpose PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gazed_headpose PUBLIC gazed_common opencv_core opencv_imgproc opencv_video opencv_calib3d opencv_objdetect Eigen3::Eigen Ceres::ceres)

add_subdirectory(baseline)
add_subdirectory(fused)
