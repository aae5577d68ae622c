#pragma once

// The perception loop closed through the simulated robot: the real SimWorld (physics and
// head servos at 1 kHz) and eye images rendered at 30 Hz, where a test may move an
// object kinematically (the pursuit ball) or take it away. Truth is for scoring only.

#include <deque>
#include <functional>
#include <map>
#include <memory>

#include "robot_sim/render/renderer.h"
#include "robot_sim/sim_world.h"
#include "tracking/gaze_link.h"
#include "tracking/gaze_loop.h"

namespace gazed::tracking {

/// Head state of the simulated robot now, in tracking's terms.
HeadState HeadStateOf(const sim::SimWorld& world);

class ClosedLoop {
 public:
  static constexpr int kStepsPerFrame = 33;  // 1 kHz physics, ~30 Hz frames

  /// Loads four_objects.json; the head starts at `start` (held until it settles).
  ClosedLoop(const GazeLoop::Options& options, const JointAngles& start, Egomap* egomap = nullptr);

  /// Runs `seconds` of sim time; `on_frame` sees each frame's result, `on_tick` runs after
  /// each 1 ms step (after the loop's commands are applied).
  void Run(double seconds, const std::function<void(const LoopResult&)>& on_frame = {},
           const std::function<void()>& on_tick = {});
  /// From now on the neck pan follows `script(t)` instead of the loop's command.
  void ScriptNeckPan(std::function<double(double)> script) { neck_script_ = std::move(script); }
  /// From now on each frame reaches the loop `seconds` of sim time after it was taken, as
  /// a busy perception thread sees it (0: at once). The head goes on moving meanwhile.
  void set_frame_latency(double seconds) { latency_steps_ = static_cast<int>(seconds * 1000 + 0.5); }

  /// Draws scene object `index` at `X_WorldObject` instead of where physics has it.
  void Override(int object_index, const Eigen::Isometry3d& X_WorldObject);
  /// Where object `index` is drawn (override or physics truth): scoring only.
  Eigen::Vector3d ObjectCentre(int object_index) const;
  /// Pixel of object `index` in an eye now: scoring only.
  Eigen::Vector2d TruthPixel(int object_index, sim::Eye eye = sim::Eye::kLeft) const;
  int ObjectIndex(const std::string& id) const;
  /// Renders both eyes now, and the left eye's ground-truth ids if asked (scoring only).
  StereoFrame Frame(cv::Mat* left_ids = nullptr);
  /// Ground-truth ids (CV_16U) of the left image last handed to the loop: scoring only.
  const cv::Mat& delivered_ids() const { return delivered_ids_; }
  /// Ground-truth id (sim::Visual::truth_id) at the left image's centre now: scoring only.
  uint16_t TruthIdAtCentre();

  sim::SimWorld& world() { return world_; }
  /// The perception half (frames and requests) and the controller half (every step).
  GazeLoop& loop() { return *loop_; }
  const GazeControl& control() const { return *control_; }
  const Pinhole& camera() const { return camera_; }

 private:
  void Tick();
  void Render(sim::Eye eye, cv::Mat* rgb, cv::Mat* ids);

  sim::SimWorld world_;
  Pinhole camera_;
  std::unique_ptr<render::Renderer> renderer_;
  std::vector<render::Instance> instances_;
  std::map<int, Eigen::Isometry3d> overrides_;  // by object index
  GazeLink link_;
  std::unique_ptr<GazeControl> control_;  // before loop_: it reports the start on link_
  std::unique_ptr<GazeLoop> loop_;
  std::function<double(double)> neck_script_;
  int latency_steps_ = 0;
  long steps_ = 0;                                     // since construction
  struct InFlight {
    long arrives_at_step;
    StereoFrame frame;
    cv::Mat left_ids;
  };
  std::deque<InFlight> in_flight_;  // frames taken, waiting for their latency
  cv::Mat delivered_ids_;
};

}  // namespace gazed::tracking
