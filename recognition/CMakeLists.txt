# gazed_recognition: orientation catalog, oriented regions, pair hashing, object memory (thesis ch. 4, 5, 7).
# No sources yet: an interface target that carries the module's dependencies, so code
# and tests link against it from the start. It becomes a static library with its first .cc.
add_library(gazed_recognition INTERFACE)
target_link_libraries(gazed_recognition INTERFACE opencv_core opencv_imgproc opencv_features2d Eigen3::Eigen)
