#pragma once

#include <string>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace gazed {

/// DDS topic names and QoS, laid out as ROS 2 does (the "rt/" prefix, sensor_msgs types),
/// so `ros2 topic echo /gazed/camera/image_raw` on the same domain reads gazed's streams.

/// Camera frames, sensor_msgs/msg/Image: "rt/gazed/<camera>/image_raw".
std::string ImageTopic(const std::string& camera_name);
/// Pose of a camera's optical frame for each frame, geometry_msgs/PoseStamped in "world":
/// "rt/gazed/<camera>/pose" (same stamp as the frame; same QoS as frames).
std::string PoseTopic(const std::string& camera_name);
/// flat-track's head pose for each frame of a camera, gaze_msgs/HeadPose:
/// "rt/gazed/<camera>/head_pose" (same stamp as the frame; same QoS as frames).
std::string HeadPoseTopic(const std::string& camera_name);
/// Optical frame of a camera's images: "<camera>_optical_frame".
std::string OpticalFrameId(const std::string& camera_name);
/// The gaze (joints, controller, tracker) once per frame, gaze_msgs/msg/GazeState; same
/// QoS as frames.
inline constexpr const char* kGazeStateTopic = "rt/gazed/gaze_state";
/// The attention map of the left eye as a heat-map image (sensor_msgs/Image, rgb8):
/// ImageTopic(kAttentionCamera) = "rt/gazed/attention/image_raw".
inline constexpr const char* kAttentionCamera = "attention";
/// Each finished poke, gaze_msgs/Segmentation, and its object's mask (sensor_msgs/Image,
/// mono8); reliable, the last one kept for late joiners (StatusWriterQos).
inline constexpr const char* kSegmentationTopic = "rt/gazed/segmentation";
inline constexpr const char* kSegmentationMaskTopic = "rt/gazed/segmentation/mask";
/// What recognition found on each left-eye frame it searched, gaze_msgs/Recognition;
/// reliable, the last one kept (StatusWriterQos).
inline constexpr const char* kRecognitionTopic = "rt/gazed/recognition";
/// Heartbeat, gaze_msgs/msg/Status.
inline constexpr const char* kStatusTopic = "rt/gazed/status";

/// A robot served over DDS (robot-sim, or a real robot): its eyes' frames,
/// "rt/robot/<eye>/image_raw" (eye: left_eye, right_eye), its state (gaze_msgs/RobotState)
/// and the joint commands it takes (gaze_msgs/JointCommand).
std::string RobotImageTopic(const std::string& eye_name);
/// The pose of a robot's eye camera for each frame, as PoseTopic: "rt/robot/<eye>/pose".
std::string RobotPoseTopic(const std::string& eye_name);
inline constexpr const char* kRobotStateTopic = "rt/robot/state";
inline constexpr const char* kJointCommandTopic = "rt/robot/joint_command";

/// Frames: reliable keep-last-4, volatile. Reliable writers match both reliable readers
/// (ROS 2's default) and best-effort ones (its sensor-data profile); keep-last means a slow
/// reader loses old frames rather than stalling the camera.
eprosima::fastdds::dds::DataWriterQos FrameWriterQos();
/// Readers of frames: reliable keep-last-4, so none are lost on a healthy link.
eprosima::fastdds::dds::DataReaderQos FrameReaderQos();

/// Joint commands: reliable keep-all, so none is lost.
eprosima::fastdds::dds::DataWriterQos CommandWriterQos();
eprosima::fastdds::dds::DataReaderQos CommandReaderQos();

/// Heartbeat and robot state: reliable, transient-local keep-last-1, so a late joiner
/// gets the latest.
eprosima::fastdds::dds::DataWriterQos StatusWriterQos();
eprosima::fastdds::dds::DataReaderQos StatusReaderQos();

}  // namespace gazed
