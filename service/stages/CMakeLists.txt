# Perception stages on the frame loop: gaze, head pose, segmentation and recognition.
add_library(gazed_stages STATIC camera_pinhole.cc gaze_events.cc gaze_requests.cc gaze_snapshot.cc gaze_stage.cc
                                head_pose_stage.cc recognition_stage.cc segmentation_stage.cc)
gazed_warnings(gazed_stages)
target_link_libraries(gazed_stages PUBLIC gazed_robot gazed_tracking gazed_headpose gazed_fused_head_pose gazed_segmentation gazed_recognition PRIVATE opencv_imgproc)
