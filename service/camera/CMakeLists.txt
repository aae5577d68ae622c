# Frames, where they come from (test scene, video file), and the frame loop.
add_library(gazed_camera STATIC camera_options.cc frame_loop.cc frame_sources.cc test_scene.cc)
gazed_warnings(gazed_camera)
target_link_libraries(gazed_camera PUBLIC gazed_base PRIVATE opencv_imgproc opencv_videoio)
