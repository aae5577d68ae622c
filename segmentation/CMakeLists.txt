# gazed_segmentation: motion models, contact detection, graph-cut figure/ground (thesis ch. 3, 6).
# No sources yet: an interface target that carries the module's dependencies, so code
# and tests link against it from the start. It becomes a static library with its first .cc.
add_library(gazed_segmentation INTERFACE)
target_link_libraries(gazed_segmentation INTERFACE opencv_core opencv_imgproc opencv_video)
