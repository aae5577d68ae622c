#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "service/camera/camera_options.h"
#include "service/robot/robot.h"
#include "service/robot/sim_robot_options.h"

namespace gazed {

/// The simulated robot (robot_sim) behind the Robot interface, on its own thread: physics at 1 kHz, the eye
/// cameras rendered every 1 / camera.rate_hz of sim time. "realtime" paces the physics to
/// the wall clock, "fast" runs it flat out, "paused" moves only on Step(). Frames are
/// stamped with sim time. In fast and paused mode the simulation waits until each eye's
/// frames are taken, so lock-step loses none: someone must read both EyeSource()s, or
/// Step() never returns. All methods are thread-safe.
class SimRobot final : public Robot, public SimClock {
 public:
  /// Loads the scene and starts the thread (which makes the GL context).
  /// The eyes take `camera`'s size, rate and field of view. @throws ConfigError for
  /// options that are not valid or a bad scene file, std::runtime_error if rendering fails.
  SimRobot(const SimRobotOptions& sim, const CameraOptions& camera);
  ~SimRobot() override;  // stops the thread

  std::string description() const override { return "sim:" + sim_.scene_path; }
  /// Next() blocks until the sim renders the eye's next frame.
  std::unique_ptr<FrameSource> EyeSource(sim::Eye eye) override;
  void SetHeadPosition(sim::HeadJoint joint, double q_rad) override;
  void SetHeadVelocity(sim::HeadJoint joint, double v_rad_s) override;
  void SetArmPosition(sim::Arm arm, sim::ArmJoint joint, double q_rad) override;
  void SetArmTorque(sim::Arm arm, sim::ArmJoint joint, double torque_nm) override;
  RobotState State() const override;
  void SetHeadControl(HeadControl control) override;
  void SetArmControl(ArmControl control) override;
  SimClock* sim_clock() override { return this; }

  SimClockReport Clock() const override;
  SimClockReport Pause() override;
  SimClockReport Resume() override;
  SimClockReport Step(uint32_t steps) override;
  SimClockReport Reset() override;
  SimClockReport PersonPoke(const std::string& object_id, double direction_rad) override;
  SimClockReport PlaceObject(const std::string& object_id, const std::optional<Eigen::Vector2d>& xy_W) override;

  struct Shared;  // state shared with the eye sources

 private:
  SimRobotOptions sim_;
  CameraOptions camera_;
  std::shared_ptr<Shared> state_;
  std::jthread thread_;
};

}  // namespace gazed
