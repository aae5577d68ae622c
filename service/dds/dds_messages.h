#pragma once

#include <cstdint>
#include <string>

#include "builtin_interfaces/msg/Time.h"
#include "gaze_msgs/msg/HeadPose.h"
#include "gaze_msgs/msg/Status.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "headpose/flat_track.h"
#include "sensor_msgs/msg/Image.h"
#include "service/base/frame.h"
#include "service/base/status_board.h"

namespace gazed {

/// ns since the epoch <-> builtin_interfaces/Time (sec may be negative before 1970).
builtin_interfaces::msg::Time ToStamp(int64_t ns);
int64_t FromStamp(const builtin_interfaces::msg::Time& stamp);

/// Fills `message` (rgb8 for CV_8UC3 RGB, mono8 for CV_8UC1) from `image`, reusing its
/// buffers. @pre image is CV_8UC3 or CV_8UC1.
void ToImageMessage(const cv::Mat& image, int64_t stamp_ns, const std::string& frame_id,
                    sensor_msgs::msg::Image* message);
/// The same for a frame (rgb8, header stamp = its capture time).
inline void ToImageMessage(const Frame& frame, const std::string& frame_id, sensor_msgs::msg::Image* image) {
  ToImageMessage(frame.rgb, frame.stamp_ns, frame_id, image);
}

/// A pose (X_ParentChild) stamped `stamp_ns` in frame `parent`.
geometry_msgs::msg::PoseStamped ToPoseMessage(const Eigen::Isometry3d& X, int64_t stamp_ns,
                                              const std::string& parent);
Eigen::Isometry3d FromPoseMessage(const geometry_msgs::msg::Pose& pose);

/// A head pose tracker's estimate, and the points it followed, for a frame stamped
/// `stamp_ns` in optical frame `frame_id`.
gaze_msgs::msg::HeadPose ToHeadPoseMessage(const headpose::HeadPoseEstimate& estimate,
                                           const std::vector<headpose::TrackedPoint>& points, int64_t stamp_ns,
                                           const std::string& frame_id);

/// The heartbeat for `snapshot`, stamped `now_ns`.
gaze_msgs::msg::Status ToStatusMessage(const StatusSnapshot& snapshot, int64_t now_ns);

}  // namespace gazed
