#include "service/robot/sim_robot.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <future>
#include <optional>

#include "common/units.h"
#include "robot_sim/scene.h"
#include "robot_sim/sim_cameras.h"
#include "robot_sim/sim_world.h"
#include "service/base/config_error.h"
#include "service/base/log.h"
#include "service/base/rate_meter.h"

namespace gazed {
namespace {

constexpr uint32_t kMaxSteps = 100000;
// Frames queued per eye in realtime mode, where a slow consumer loses the oldest, as with
// a camera; in fast and paused mode the simulation draws the next frame only once the last
// has been taken, so lock-step loses none.
constexpr size_t kQueuedFrames = 2;

using Clock = std::chrono::steady_clock;

RobotState StateOf(const sim::SimWorld& world) {
  RobotState robot;
  robot.time_s = world.time_s();
  for (int j = 0; j < sim::kHeadJointCount; ++j) robot.head[j] = world.head_joint(static_cast<sim::HeadJoint>(j));
  for (sim::Arm arm : {sim::Arm::kLeft, sim::Arm::kRight}) {
    for (int j = 0; j < sim::kArmJointCount; ++j) {
      robot.arms[static_cast<int>(arm)][j] = world.arm_joint(arm, static_cast<sim::ArmJoint>(j));
    }
  }
  robot.gyro_rad_s = world.gyro_rad_s();
  return robot;
}

void ApplyHeadControl(const Robot::HeadControl& control, sim::SimWorld& world) {
  const std::optional<Robot::HeadPositions> positions = control(StateOf(world));
  if (!positions) return;
  for (int j = 0; j < sim::kHeadJointCount; ++j) {
    const auto joint = static_cast<sim::HeadJoint>(j);
    const double q = (*positions)[static_cast<size_t>(j)];
    if (std::isfinite(q)) world.SetHeadPosition(joint, sim::ClampHeadPosition(joint, q));  // NaN: ignored
  }
}

void ApplyArmControl(const Robot::ArmControl& control, sim::SimWorld& world) {
  const std::optional<Robot::ArmPositions> positions = control(StateOf(world));
  if (!positions) return;
  for (sim::Arm arm : {sim::Arm::kLeft, sim::Arm::kRight}) {
    for (int j = 0; j < sim::kArmJointCount; ++j) {
      const auto joint = static_cast<sim::ArmJoint>(j);
      const double q = (*positions)[static_cast<size_t>(arm)][static_cast<size_t>(j)];
      if (std::isfinite(q)) world.SetArmPosition(arm, joint, sim::ClampArmPosition(joint, q));  // NaN: kept
    }
  }
}

// The `n`th scripted poke (SimRobot::Options::push_every_s): objects in turn, the
// direction turning by the golden angle so no two pokes push the same way.
void Push(sim::SimWorld& world, uint64_t n) {
  constexpr double kSpeed = 0.4, kGoldenAngle = 2.39996;
  const std::vector<sim::ObjectTruth> objects = world.objects();
  if (objects.empty()) return;
  const sim::ObjectTruth& object = objects[n % objects.size()];
  const double direction = static_cast<double>(n) * kGoldenAngle;
  world.Push(object.id, kSpeed * Eigen::Vector3d(std::cos(direction), std::sin(direction), 0));
  GAZED_LOG(Info) << "sim: scripted poke " << n << ": '" << object.id << "' struck to " << kSpeed << " m/s toward "
                  << std::lround(Deg(std::remainder(direction, 2 * M_PI))) << " deg";
}

}  // namespace

struct SimRobot::Shared {
  mutable std::mutex mutex;
  std::condition_variable_any changed;
  std::unique_ptr<sim::SimWorld> world;
  bool paused = false;
  uint64_t pending_steps = 0, steps = 0;
  bool reset_requested = false;
  double real_time_factor = 0;
  std::deque<Frame> eye_frames[2];
  uint64_t eye_sequence[2] = {0, 0};
  Robot::HeadControl head_control;
  Robot::ArmControl arm_control;

  SimClockReport Report(const std::string& mode) const {
    return {world->time_s(), steps, 0.001, paused, mode, real_time_factor};
  }
};

namespace {

class EyeSource final : public FrameSource {
 public:
  EyeSource(std::shared_ptr<SimRobot::Shared> state, sim::Eye eye, std::string description, cv::Size size)
      : state_(std::move(state)), eye_(static_cast<int>(eye)), description_(std::move(description)), size_(size) {}

  std::optional<Frame> Next(const std::stop_token& stop) override {
    std::unique_lock<std::mutex> lock(state_->mutex);
    state_->changed.wait(lock, stop, [&] { return !state_->eye_frames[eye_].empty(); });
    if (stop.stop_requested()) return std::nullopt;
    Frame frame = std::move(state_->eye_frames[eye_].front());
    state_->eye_frames[eye_].pop_front();
    state_->changed.notify_all();  // room for the next frame
    return frame;
  }
  std::string description() const override { return description_; }
  cv::Size size() const override { return size_; }

 private:
  std::shared_ptr<SimRobot::Shared> state_;
  int eye_;
  std::string description_;
  cv::Size size_;
};

}  // namespace

SimRobot::SimRobot(const SimRobotOptions& sim, const CameraOptions& camera)
    : sim_(sim), camera_(camera), state_(std::make_shared<Shared>()) {
  if (std::string why; !sim.IsValid(&why) || !camera.IsValid(&why)) throw ConfigError(why);
  try {
    state_->world = std::make_unique<sim::SimWorld>(sim::LoadScene(sim.scene_path));
  } catch (const sim::SceneError& error) {
    throw ConfigError(std::string("robot.scene: ") + error.what());
  }
  state_->paused = sim.mode == SimMode::kPaused;
  std::promise<void> started;
  auto ready = started.get_future();
  thread_ = std::jthread([this, &started](std::stop_token stop) {
    std::optional<sim::SimCameras> cameras;
    try {
      sim::SimCameras::Options camera_options;
      camera_options.camera = render::CameraModel::FromFieldOfView(camera_.width, camera_.height, Rad(camera_.fov_deg));
      cameras.emplace(*state_->world, camera_options);
      started.set_value();
    } catch (...) {
      started.set_exception(std::current_exception());
      return;
    }
    const int steps_per_frame = std::max(1, static_cast<int>(std::lround(1000 / camera_.rate_hz)));
    const uint64_t steps_per_push = static_cast<uint64_t>(std::llround(sim_.push_every_s * 1000));  // 1 ms steps
    auto wall_start = Clock::now();
    double sim_start = 0;
    RateMeter rate(1'000'000'000);
    std::unique_lock<std::mutex> lock(state_->mutex);
    while (!stop.stop_requested()) {
      if (state_->reset_requested) {
        state_->world->Reset();
        state_->steps = 0;
        for (auto& queue : state_->eye_frames) queue.clear();  // frames from before the reset
        state_->reset_requested = false;
        wall_start = Clock::now();
        sim_start = 0;
        state_->changed.notify_all();
      }
      if (state_->paused && state_->pending_steps == 0) {
        state_->changed.wait(lock, stop, [&] { return !state_->paused || state_->pending_steps > 0 || state_->reset_requested; });
        wall_start = Clock::now();
        sim_start = state_->world->time_s();
        continue;
      }
      if (sim_.mode == SimMode::kRealtime && !state_->paused) {
        const auto due = wall_start + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double>(state_->world->time_s() - sim_start));
        if (due > Clock::now()) {
          state_->changed.wait_until(lock, stop, due, [&] { return state_->paused || state_->reset_requested; });
          continue;
        }
      }
      if (state_->head_control) ApplyHeadControl(state_->head_control, *state_->world);
      if (state_->arm_control) ApplyArmControl(state_->arm_control, *state_->world);
      state_->world->Step(1);
      ++state_->steps;
      if (steps_per_push > 0 && state_->steps % steps_per_push == 0) Push(*state_->world, state_->steps / steps_per_push);
      if (state_->pending_steps > 0 && --state_->pending_steps == 0) state_->changed.notify_all();
      const int64_t now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch()).count();
      rate.Record(now_ns);
      state_->real_time_factor = rate.RateHz(now_ns) * 0.001;  // steps per second * 1 ms
      if (state_->steps % steps_per_frame == 0) {
        const std::array<sim::EyeView, 2> views = {cameras->Capture(sim::Eye::kLeft), cameras->Capture(sim::Eye::kRight)};
        // Drawn with the world let go: behind real time this loop never waits, and the state,
        // the commands and the eyes' readers take their turn while a frame is drawn.
        lock.unlock();
        std::array<sim::EyeImage, 2> images = {cameras->Draw(views[0]), cameras->Draw(views[1])};
        lock.lock();
        for (int e = 0; e < 2 && !state_->reset_requested; ++e) {  // a reset drops the frames
          auto& queue = state_->eye_frames[e];
          if (sim_.mode != SimMode::kRealtime) {
            // A reset wins over waiting: with nobody taking frames it would wait forever.
            // Lock-step: the next frame is drawn once the last has been taken.
            state_->changed.wait(lock, stop, [&] { return queue.empty() || state_->reset_requested; });
            if (state_->reset_requested) break;
          }
          if (queue.size() >= kQueuedFrames) queue.pop_front();
          queue.push_back(Frame{std::move(images[e].rgb), static_cast<int64_t>(std::llround(images[e].sim_time_s * 1e9)),
                                state_->eye_sequence[e]++, images[e].X_WorldCamera});
        }
        state_->changed.notify_all();
      }
    }
  });
  ready.get();  // rethrows a rendering failure
  GAZED_LOG(Info) << "sim: " << sim.scene_path << ", " << SimModeName(sim.mode) << ", eyes " << camera.width << "x"
                  << camera.height << " at " << camera.rate_hz << " Hz of sim time";
}

SimRobot::~SimRobot() {
  thread_.request_stop();
  if (thread_.joinable()) thread_.join();
}

void SimRobot::SetHeadPosition(sim::HeadJoint joint, double q_rad) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->world->SetHeadPosition(joint, q_rad);
}

void SimRobot::SetHeadVelocity(sim::HeadJoint joint, double v_rad_s) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->world->SetHeadVelocity(joint, v_rad_s);
}

void SimRobot::SetArmPosition(sim::Arm arm, sim::ArmJoint joint, double q_rad) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->world->SetArmPosition(arm, joint, q_rad);
}

void SimRobot::SetArmTorque(sim::Arm arm, sim::ArmJoint joint, double torque_nm) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->world->SetArmTorque(arm, joint, torque_nm);
}

RobotState SimRobot::State() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return StateOf(*state_->world);
}

void SimRobot::SetHeadControl(HeadControl control) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->head_control = std::move(control);
}

void SimRobot::SetArmControl(ArmControl control) {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->arm_control = std::move(control);
}

std::unique_ptr<FrameSource> SimRobot::EyeSource(sim::Eye eye) {
  return std::make_unique<gazed::EyeSource>(
      state_, eye, description() + (eye == sim::Eye::kLeft ? " left eye" : " right eye"),
      cv::Size(camera_.width, camera_.height));
}

SimClockReport SimRobot::Clock() const {
  std::lock_guard<std::mutex> lock(state_->mutex);
  return state_->Report(SimModeName(sim_.mode));
}

SimClockReport SimRobot::Pause() {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->paused = true;
  state_->changed.notify_all();
  return state_->Report(SimModeName(sim_.mode));
}

SimClockReport SimRobot::Resume() {
  std::lock_guard<std::mutex> lock(state_->mutex);
  state_->paused = false;
  state_->pending_steps = 0;
  state_->changed.notify_all();
  return state_->Report(SimModeName(sim_.mode));
}

SimClockReport SimRobot::Step(uint32_t steps) {
  if (steps < 1 || steps > kMaxSteps) {
    throw std::invalid_argument("steps: " + std::to_string(steps) + " is outside [1, " +
                                std::to_string(kMaxSteps) + "]");
  }
  std::unique_lock<std::mutex> lock(state_->mutex);
  if (!state_->paused) throw SimStateError("the simulation is running: pause it before stepping");
  state_->pending_steps += steps;
  state_->changed.notify_all();
  state_->changed.wait(lock, [&] { return state_->pending_steps == 0 || !state_->paused; });
  return state_->Report(SimModeName(sim_.mode));
}

SimClockReport SimRobot::PersonPoke(const std::string& object_id, double direction_rad) {
  const std::lock_guard<std::mutex> lock(state_->mutex);
  try {
    state_->world->PersonPoke(object_id, direction_rad);
  } catch (const sim::NoSuchObject& error) {  // the interface's types, for any robot's sim clock
    throw SimNotFound(error.what());
  } catch (const sim::NotNow& error) {
    throw SimStateError(error.what());
  }
  GAZED_LOG(Info) << "sim: the person pokes '" << object_id << "' towards " << std::lround(Deg(direction_rad)) << " deg";
  return state_->Report(SimModeName(sim_.mode));
}

SimClockReport SimRobot::PlaceObject(const std::string& object_id, const std::optional<Eigen::Vector2d>& xy_W) {
  const std::lock_guard<std::mutex> lock(state_->mutex);
  try {
    state_->world->Place(object_id, xy_W);
  } catch (const sim::NoSuchObject& error) {
    throw SimNotFound(error.what());
  } catch (const sim::NotNow& error) {
    throw SimStateError(error.what());
  }
  GAZED_LOG(Info) << "sim: '" << object_id << "' is "
                  << (xy_W ? "moved to (" + std::to_string(xy_W->x()) + ", " + std::to_string(xy_W->y()) + ") m" : "taken away");
  return state_->Report(SimModeName(sim_.mode));
}

SimClockReport SimRobot::Reset() {
  std::unique_lock<std::mutex> lock(state_->mutex);
  state_->reset_requested = true;
  state_->changed.notify_all();
  state_->changed.wait(lock, [&] { return !state_->reset_requested; });
  return state_->Report(SimModeName(sim_.mode));
}

}  // namespace gazed
