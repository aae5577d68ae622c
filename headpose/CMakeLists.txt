# gazed_headpose: flat-track head pose, dataset readers and evaluation (thesis 8.7).
# No sources yet: an interface target that carries the module's dependencies, so code
# and tests link against it from the start. It becomes a static library with its first .cc.
add_library(gazed_headpose INTERFACE)
target_link_libraries(gazed_headpose INTERFACE opencv_core opencv_imgproc opencv_video opencv_calib3d opencv_objdetect Eigen3::Eigen Ceres::ceres)
