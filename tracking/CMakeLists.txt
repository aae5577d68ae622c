# gazed_tracking: attention, tracker, gaze controller, kinematics, egomap (thesis 8.1-8.6).
# No sources yet: an interface target that carries the module's dependencies, so code
# and tests link against it from the start. It becomes a static library with its first .cc.
add_library(gazed_tracking INTERFACE)
target_link_libraries(gazed_tracking INTERFACE opencv_core opencv_imgproc opencv_video opencv_objdetect Eigen3::Eigen SQLite::SQLite3)
