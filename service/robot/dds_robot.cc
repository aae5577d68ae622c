#include "service/robot/dds_robot.h"

#include <cmath>
#include <deque>
#include <stdexcept>

#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/base/log.h"
#include "service/base/pacer.h"
#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"
#include "service/robot/robot_messages.h"

namespace gazed {
namespace {

const char* EyeName(sim::Eye eye) { return eye == sim::Eye::kLeft ? "left_eye" : "right_eye"; }

// One eye's frames from the robot's image topic, with the camera pose from its pose
// topic when the robot publishes one (written before its frame, with the same stamp).
class DdsEyeSource final : public FrameSource {
 public:
  DdsEyeSource(DdsParticipant& dds, const std::string& eye, cv::Size size)
      : topic_(RobotImageTopic(eye)),
        size_(size),
        reader_(dds, topic_, FrameReaderQos()),
        pose_reader_(dds, RobotPoseTopic(eye), FrameReaderQos()) {}

  std::optional<Frame> Next(const std::stop_token& stop) override {
    sensor_msgs::msg::Image image;
    int64_t sequence = 0;
    while (!stop.stop_requested()) {
      if (!reader_.Take(0.1, &image, &sequence)) continue;
      if (image.encoding() != "rgb8" || image.data().size() < static_cast<size_t>(image.step()) * image.height()) {
        continue;  // not a frame this service can use
      }
      Frame frame;
      frame.rgb = cv::Mat(static_cast<int>(image.height()), static_cast<int>(image.width()), CV_8UC3,
                          image.data().data(), image.step())
                      .clone();
      frame.stamp_ns = FromStamp(image.header().stamp());
      frame.sequence = static_cast<uint64_t>(sequence);
      frame.X_WorldCamera = PoseAt(frame.stamp_ns);
      return frame;
    }
    return std::nullopt;
  }
  std::string description() const override { return "dds:" + topic_; }
  cv::Size size() const override { return size_; }

 private:
  // The pose stamped `stamp_ns`, from the poses received so far (older ones are dropped).
  std::optional<Eigen::Isometry3d> PoseAt(int64_t stamp_ns) {
    geometry_msgs::msg::PoseStamped pose;
    while (pose_reader_.Take(0.0, &pose)) poses_.emplace_back(FromStamp(pose.header().stamp()), FromPoseMessage(pose.pose()));
    // The pose may trail its frame by a moment on another reader: wait briefly, once.
    if ((poses_.empty() || poses_.back().first < stamp_ns) && pose_reader_.Take(0.02, &pose))
      poses_.emplace_back(FromStamp(pose.header().stamp()), FromPoseMessage(pose.pose()));
    while (!poses_.empty() && poses_.front().first < stamp_ns) poses_.pop_front();
    if (poses_.empty() || poses_.front().first != stamp_ns) return std::nullopt;
    return poses_.front().second;
  }

  std::string topic_;
  cv::Size size_;
  TypedReader<sensor_msgs::msg::ImagePubSubType> reader_;
  TypedReader<geometry_msgs::msg::PoseStampedPubSubType> pose_reader_;
  std::deque<std::pair<int64_t, Eigen::Isometry3d>> poses_;
};

}  // namespace

DdsRobot::DdsRobot(DdsParticipant& dds, double wait_s, cv::Size eye_size)
    : dds_(dds),
      description_("dds:" + dds.transport_summary()),
      eye_size_(eye_size),
      state_reader_(dds, kRobotStateTopic, StatusReaderQos()),
      command_writer_(dds, kJointCommandTopic, CommandWriterQos()) {
  gaze_msgs::msg::RobotState message;
  if (!state_reader_.Take(wait_s, &message)) {
    throw std::runtime_error("no robot on " + std::string(kRobotStateTopic) + " (" + dds.transport_summary() +
                             ") within " + std::to_string(static_cast<int>(wait_s)) +
                             " s: start robot-sim on the same DDS domain");
  }
  latest_ = FromRobotStateMessage(message);
  control_thread_ = std::jthread([this](const std::stop_token& stop) {
    Pacer pacer(200);
    while (pacer.WaitNextTick(stop)) Tick();
  });
}

std::unique_ptr<FrameSource> DdsRobot::EyeSource(sim::Eye eye) {
  return std::make_unique<DdsEyeSource>(dds_, EyeName(eye), eye_size_);
}

void DdsRobot::Send(const std::string& joint, CommandMode mode, double value) {
  gaze_msgs::msg::JointCommand command = MakeJointCommand(joint, mode, value);
  CheckJointCommand(command);
  if (!command_writer_.Write(command)) throw std::runtime_error("DDS refused the joint command for " + joint);
}

void DdsRobot::SetHeadPosition(sim::HeadJoint joint, double q_rad) {
  Send(std::string("head/") + sim::HeadJointName(joint), CommandMode::kPosition, q_rad);
}

void DdsRobot::SetHeadVelocity(sim::HeadJoint joint, double v_rad_s) {
  Send(std::string("head/") + sim::HeadJointName(joint), CommandMode::kVelocity, v_rad_s);
}

void DdsRobot::SetArmPosition(sim::Arm arm, sim::ArmJoint joint, double q_rad) {
  Send(std::string(sim::ArmName(arm)) + "_arm/" + sim::ArmJointName(joint), CommandMode::kPosition, q_rad);
}

void DdsRobot::SetArmTorque(sim::Arm arm, sim::ArmJoint joint, double torque_nm) {
  Send(std::string(sim::ArmName(arm)) + "_arm/" + sim::ArmJointName(joint), CommandMode::kTorque, torque_nm);
}

RobotState DdsRobot::State() const {
  std::lock_guard<std::mutex> lock(mutex_);
  gaze_msgs::msg::RobotState message;
  while (state_reader_.Take(0, &message)) latest_ = FromRobotStateMessage(message);
  return latest_;
}

void DdsRobot::SetHeadControl(HeadControl control) {
  const std::lock_guard<std::mutex> lock(control_mutex_);
  head_control_ = std::move(control);
}

void DdsRobot::SetArmControl(ArmControl control) {
  const std::lock_guard<std::mutex> lock(control_mutex_);
  arm_control_ = std::move(control);
}

void DdsRobot::SendReference(const std::string& joint, double q_rad) {
  try {
    Send(joint, CommandMode::kPosition, q_rad);
  } catch (const std::exception& error) {
    // A full writer queue loses this tick's reference, not the service: the next follows in 5 ms.
    if (refused_++ % 1000 == 0) {
      GAZED_LOG(Warn) << error.what() << " (" << refused_ << " so far)";
    }
  }
}

void DdsRobot::Tick() {
  const std::lock_guard<std::mutex> lock(control_mutex_);
  if (!head_control_ && !arm_control_) return;
  const RobotState state = State();
  if (const std::optional<HeadPositions> head = head_control_ ? head_control_(state) : std::nullopt) {
    for (int j = 0; j < sim::kHeadJointCount; ++j) {
      const auto joint = static_cast<sim::HeadJoint>(j);
      const double q = (*head)[static_cast<size_t>(j)];
      if (std::isfinite(q)) SendReference(std::string("head/") + sim::HeadJointName(joint), sim::ClampHeadPosition(joint, q));
    }
  }
  if (const std::optional<ArmPositions> arms = arm_control_ ? arm_control_(state) : std::nullopt) {
    for (sim::Arm arm : {sim::Arm::kLeft, sim::Arm::kRight}) {
      for (int j = 0; j < sim::kArmJointCount; ++j) {
        const auto joint = static_cast<sim::ArmJoint>(j);
        const double q = (*arms)[static_cast<size_t>(arm)][static_cast<size_t>(j)];
        if (std::isfinite(q)) {
          SendReference(std::string(sim::ArmName(arm)) + "_arm/" + sim::ArmJointName(joint), sim::ClampArmPosition(joint, q));
        }
      }
    }
  }
}

}  // namespace gazed
