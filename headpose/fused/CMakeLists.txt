# gazed_fused_head_pose: flat-track and the landmark baseline in one filter, and the three
# trackers by name.
add_library(gazed_fused_head_pose STATIC fused_head_pose.cc head_pose_trackers.cc)
gazed_warnings(gazed_fused_head_pose)
target_link_libraries(gazed_fused_head_pose PUBLIC gazed_headpose gazed_landmark_baseline)
