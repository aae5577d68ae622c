#include "service/dds/dds_messages.h"

#include <chrono>

#include "service/base/demand.h"
#include "service/base/version.h"

namespace gazed {

builtin_interfaces::msg::Time ToStamp(int64_t ns) {
  builtin_interfaces::msg::Time stamp;
  int64_t sec = ns / 1'000'000'000;
  int64_t nanosec = ns % 1'000'000'000;
  if (nanosec < 0) {
    nanosec += 1'000'000'000;
    --sec;
  }
  stamp.sec(static_cast<int32_t>(sec));
  stamp.nanosec(static_cast<uint32_t>(nanosec));
  return stamp;
}

int64_t FromStamp(const builtin_interfaces::msg::Time& stamp) {
  return static_cast<int64_t>(stamp.sec()) * 1'000'000'000 + stamp.nanosec();
}

void ToImageMessage(const cv::Mat& image, int64_t stamp_ns, const std::string& frame_id,
                    sensor_msgs::msg::Image* message) {
  GAZED_DEMAND(image.type() == CV_8UC3 || image.type() == CV_8UC1);
  message->header().stamp(ToStamp(stamp_ns));
  message->header().frame_id(frame_id);
  message->height(static_cast<uint32_t>(image.rows));
  message->width(static_cast<uint32_t>(image.cols));
  message->encoding(image.channels() == 3 ? "rgb8" : "mono8");
  message->is_bigendian(0);
  const size_t step = static_cast<size_t>(image.cols) * static_cast<size_t>(image.channels());
  message->step(static_cast<uint32_t>(step));
  std::vector<uint8_t>& data = message->data();
  data.resize(step * static_cast<size_t>(image.rows));
  for (int row = 0; row < image.rows; ++row) {
    const uint8_t* source = image.ptr<uint8_t>(row);
    std::copy(source, source + step, data.data() + step * static_cast<size_t>(row));
  }
}

geometry_msgs::msg::PoseStamped ToPoseMessage(const Eigen::Isometry3d& X, int64_t stamp_ns,
                                              const std::string& parent) {
  geometry_msgs::msg::PoseStamped message;
  message.header().stamp(ToStamp(stamp_ns));
  message.header().frame_id(parent);
  const Eigen::Quaterniond q(X.linear());
  message.pose().position().x(X.translation().x());
  message.pose().position().y(X.translation().y());
  message.pose().position().z(X.translation().z());
  message.pose().orientation().x(q.x());
  message.pose().orientation().y(q.y());
  message.pose().orientation().z(q.z());
  message.pose().orientation().w(q.w());
  return message;
}

Eigen::Isometry3d FromPoseMessage(const geometry_msgs::msg::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position().x(), pose.position().y(), pose.position().z());
  X.linear() = Eigen::Quaterniond(pose.orientation().w(), pose.orientation().x(), pose.orientation().y(),
                                  pose.orientation().z())
                   .normalized()
                   .toRotationMatrix();
  return X;
}

gaze_msgs::msg::Status ToStatusMessage(const StatusSnapshot& snapshot, int64_t now_ns) {
  gaze_msgs::msg::Status status;
  status.header().stamp(ToStamp(now_ns));
  status.header().frame_id("");
  status.version(kVersion);
  status.uptime_s(std::chrono::duration<double>(snapshot.uptime).count());
  status.frame_rate_hz(snapshot.frame_rate_hz);
  status.frames_processed(snapshot.frames_processed);
  status.camera_source(snapshot.cameras.empty() ? "" : snapshot.cameras[0].source);
  status.robot_source(snapshot.robot_source);
  for (const auto& module : snapshot.modules) {
    if (module.state == ModuleState::kRunning) status.modules().push_back(module.name);
  }
  return status;
}

gaze_msgs::msg::HeadPose ToHeadPoseMessage(const headpose::HeadPoseEstimate& estimate,
                                           const std::vector<headpose::TrackedPoint>& points, int64_t stamp_ns,
                                           const std::string& frame_id) {
  gaze_msgs::msg::HeadPose message;
  message.header().stamp(ToStamp(stamp_ns));
  message.header().frame_id(frame_id);
  message.tracked(estimate.tracked);
  message.oriented(estimate.oriented);
  message.reinitialised(estimate.reinitialised);
  message.held(estimate.held);
  const headpose::FlatTrackCoordinates& c = estimate.coords;
  gaze_msgs::msg::FlatTrackCoordinates& f = message.flat_track();
  f.x(c.x), f.y(c.y), f.z(c.z), f.theta(c.theta), f.sx(c.sx), f.sy(c.sy);
  message.yaw_deg(estimate.euler.yaw);
  message.pitch_deg(estimate.euler.pitch);
  message.roll_deg(estimate.euler.roll);
  message.x(estimate.position.x());
  message.y(estimate.position.y());
  message.z(estimate.position.z());
  message.confidence(estimate.confidence);
  for (const headpose::TrackedPoint& p : points) {
    gaze_msgs::msg::TrackedPoint point;
    point.u(p.u), point.v(p.v), point.side(static_cast<int16_t>(p.side));
    message.points().push_back(point);
  }
  return message;
}

}  // namespace gazed
