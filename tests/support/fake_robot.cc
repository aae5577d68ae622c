#include "tests/support/fake_robot.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace gazed::testing {
namespace {

void CheckFinite(double value, const char* what) {
  if (!std::isfinite(value)) throw sim::RobotCommandError(std::string(what) + " must be a finite number");
}

}  // namespace

void FakeRobot::SetHeadPosition(sim::HeadJoint joint, double q_rad) {
  CheckFinite(q_rad, "head position");
  const std::lock_guard lock(shared_->mutex);
  shared_->state.head[static_cast<size_t>(joint)].q_rad = q_rad;
}

void FakeRobot::SetHeadVelocity(sim::HeadJoint joint, double v_rad_s) {
  CheckFinite(v_rad_s, "head velocity");
  const std::lock_guard lock(shared_->mutex);
  shared_->state.head[static_cast<size_t>(joint)].qdot_rad_s = v_rad_s;
}

void FakeRobot::SetArmPosition(sim::Arm arm, sim::ArmJoint joint, double q_rad) {
  CheckFinite(q_rad, "arm position");
  const std::lock_guard lock(shared_->mutex);
  shared_->state.arms[static_cast<size_t>(arm)][static_cast<size_t>(joint)].q_rad = q_rad;
}

void FakeRobot::SetArmTorque(sim::Arm arm, sim::ArmJoint joint, double torque_nm) {
  CheckFinite(torque_nm, "arm torque");
  const std::lock_guard lock(shared_->mutex);
  shared_->state.arms[static_cast<size_t>(arm)][static_cast<size_t>(joint)].desired_torque_nm = torque_nm;
}

RobotState FakeRobot::State() const {
  const std::lock_guard lock(shared_->mutex);
  return shared_->state;
}

void FakeRobot::SetHeadControl(HeadControl control) {
  const std::lock_guard lock(shared_->mutex);
  shared_->control = std::move(control);
}

void FakeRobot::SetArmControl(ArmControl control) {
  const std::lock_guard lock(shared_->mutex);
  shared_->arm_control = std::move(control);
}

void FakeRobot::Tick(int ticks) {
  const std::lock_guard lock(shared_->mutex);  // as the simulator runs its controller: under its own lock
  for (int i = 0; i < ticks; ++i) {
    shared_->state.time_s += 0.001;
    if (shared_->arm_control) {
      if (const std::optional<ArmPositions> arms = shared_->arm_control(shared_->state)) {
        for (size_t a = 0; a < arms->size(); ++a) {
          for (size_t j = 0; j < (*arms)[a].size(); ++j) {
            if (std::isfinite((*arms)[a][j])) shared_->state.arms[a][j].q_rad = (*arms)[a][j];
          }
        }
      }
    }
    if (!shared_->control) continue;
    const std::optional<HeadPositions> q = shared_->control(shared_->state);
    if (!q) continue;
    for (size_t j = 0; j < q->size(); ++j)
      if (std::isfinite((*q)[j])) shared_->state.head[j].q_rad = shared_->state.head[j].setpoint_rad = (*q)[j];
  }
}

void FakeRobot::PushEyeFrame(sim::Eye eye, Frame frame) {
  {
    const std::lock_guard lock(shared_->mutex);
    shared_->frames[static_cast<size_t>(eye)].push_back(std::move(frame));
  }
  shared_->pushed.notify_all();
}

namespace {

class PushedFrames final : public FrameSource {
 public:
  PushedFrames(std::shared_ptr<void> keep, std::mutex& mutex, std::condition_variable_any& pushed,
               std::deque<Frame>& frames)
      : keep_(std::move(keep)), mutex_(mutex), pushed_(pushed), frames_(frames) {}
  std::optional<Frame> Next(const std::stop_token& stop) override {
    std::unique_lock lock(mutex_);
    if (!pushed_.wait(lock, stop, [&] { return !frames_.empty(); })) return std::nullopt;
    Frame frame = std::move(frames_.front());
    frames_.pop_front();
    return frame;
  }
  std::string description() const override { return "fake eye"; }
  cv::Size size() const override { return {320, 240}; }

 private:
  std::shared_ptr<void> keep_;
  std::mutex& mutex_;
  std::condition_variable_any& pushed_;
  std::deque<Frame>& frames_;
};

}  // namespace

std::unique_ptr<FrameSource> FakeRobot::EyeSource(sim::Eye eye) {
  return std::make_unique<PushedFrames>(shared_, shared_->mutex, shared_->pushed, shared_->frames[static_cast<size_t>(eye)]);
}

}  // namespace gazed::testing
