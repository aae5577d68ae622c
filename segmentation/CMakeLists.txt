# gazed_segmentation: apparent motion, first contact, minimum-cut figure/ground, active and
# manipulator segmentation (thesis ch. 3, 6). OpenCV only: no service, middleware or simulator.
add_library(gazed_segmentation STATIC
  apparent_motion.cc
  colour_refinement.cc
  contact_detector.cc
  manipulator_segmentation.cc
  min_cut.cc
  motion_alignment.cc
  poke_segmentation.cc
  poke_strip.cc
  poke_watcher.cc
  region_features.cc)
gazed_warnings(gazed_segmentation)
target_include_directories(gazed_segmentation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(gazed_segmentation PUBLIC gazed_common opencv_core opencv_imgproc)
