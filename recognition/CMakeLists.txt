# gazed_recognition: orientation catalog, oriented regions, pair hashing, object memory
# (thesis ch. 4, 5, 7). OpenCV and Eigen only: no service, middleware or simulator.
add_library(gazed_recognition STATIC
  boundary_samples.cc
  known_objects.cc
  object_enrolment.cc
  object_prototype.cc
  object_recogniser.cc
  orientation_catalog.cc
  orientation_filter.cc
  orientation_map.cc
  oriented_regions.cc
  pair_features.cc
  pair_hash.cc
  patch_code.cc
  steerable_filter.cc
  steered_samples.cc
  view_regions.cc
  view_clusters.cc
  view_signature.cc)
gazed_warnings(gazed_recognition)
target_include_directories(gazed_recognition PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gazed_recognition PUBLIC gazed_common opencv_core opencv_imgproc opencv_features2d Eigen3::Eigen)
