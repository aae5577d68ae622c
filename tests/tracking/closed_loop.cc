#include "tests/tracking/closed_loop.h"

#include <cstdlib>
#include <stdexcept>

#include "robot_sim/sim_cameras.h"

namespace gazed::tracking {

HeadState HeadStateOf(const sim::SimWorld& world) {
  HeadState state;
  state.time_s = world.time_s();
  for (int j = 0; j < kJointCount; ++j) state.q[j] = world.head_joint(static_cast<sim::HeadJoint>(j)).q_rad;
  state.gyro_rad_s = world.gyro_rad_s();
  return state;
}

ClosedLoop::ClosedLoop(const GazeLoop::Options& options, const JointAngles& start, Egomap* egomap)
    : world_(sim::LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json")) {
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0);
  camera_ = options.controller.camera;
  renderer_ = render::Renderer::Create();
  for (const sim::Visual& visual : world_.visuals()) {
    render::Instance instance;
    instance.mesh = renderer_->AddMesh(sim::MeshOf(visual), sim::MaterialOf(visual));
    instance.id = visual.truth_id;
    instances_.push_back(instance);
  }
  for (int j = 0; j < kJointCount; ++j) world_.SetHeadPosition(static_cast<sim::HeadJoint>(j), start[j]);
  world_.Step(1500);
  control_ = std::make_unique<GazeControl>(options.controller, HeadStateOf(world_), &link_);
  loop_ = std::make_unique<GazeLoop>(options, HeadStateOf(world_), egomap, &link_);
}

void ClosedLoop::Override(int object_index, const Eigen::Isometry3d& X_WorldObject) {
  overrides_[object_index] = X_WorldObject;
}

int ClosedLoop::ObjectIndex(const std::string& id) const {
  const std::vector<sim::ObjectSpec>& objects = world_.scene().objects;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].id == id) return static_cast<int>(i);
  }
  throw std::invalid_argument("no object " + id);
}

Eigen::Vector3d ClosedLoop::ObjectCentre(int object_index) const {
  const auto found = overrides_.find(object_index);
  if (found != overrides_.end()) return found->second.translation();
  return world_.objects()[object_index].X_WorldObject.translation();
}

Eigen::Vector2d ClosedLoop::TruthPixel(int object_index, sim::Eye eye) const {
  const Eigen::Vector3d p_C = world_.X_WorldEye(eye).inverse() * ObjectCentre(object_index);
  return camera_.Project(p_C).value_or(Eigen::Vector2d(-1e6, -1e6));
}

uint16_t ClosedLoop::TruthIdAtCentre() {
  cv::Mat rgb, ids;
  Render(sim::Eye::kLeft, &rgb, &ids);
  return ids.at<uint16_t>(static_cast<int>(camera_.cy + 0.5), static_cast<int>(camera_.cx + 0.5));
}

StereoFrame ClosedLoop::Frame(cv::Mat* left_ids) {
  StereoFrame frame;
  frame.head = HeadStateOf(world_);
  Render(sim::Eye::kLeft, &frame.left_rgb, left_ids);
  Render(sim::Eye::kRight, &frame.right_rgb, nullptr);
  return frame;
}

void ClosedLoop::Render(sim::Eye eye, cv::Mat* rgb, cv::Mat* ids) {
  const std::vector<Eigen::Isometry3d> poses = world_.visual_poses();
  const std::vector<sim::Visual>& visuals = world_.visuals();
  for (size_t i = 0; i < instances_.size(); ++i) {
    instances_[i].X_WorldObject = poses[i];
    const auto found = overrides_.find(static_cast<int>(visuals[i].truth_id) - 1);
    // An overridden object is drawn at its override, keeping its visuals' offsets.
    if (found != overrides_.end()) {
      const Eigen::Isometry3d X_WorldBody = world_.objects()[found->first].X_WorldObject;
      instances_[i].X_WorldObject = found->second * X_WorldBody.inverse() * poses[i];
    }
  }
  render::CameraModel model;
  model.width = camera_.width;
  model.height = camera_.height;
  model.fx = camera_.fx;
  model.fy = camera_.fy;
  model.cx = camera_.cx;
  model.cy = camera_.cy;
  renderer_->Render(model, world_.X_WorldEye(eye), instances_, {}, rgb, ids);
}

void ClosedLoop::Tick() {
  world_.Step(1);
  const HeadCommand command = control_->Tick(HeadStateOf(world_));
  for (int j = 0; j < kJointCount; ++j) world_.SetHeadPosition(static_cast<sim::HeadJoint>(j), command.position[j]);
  if (neck_script_) world_.SetHeadPosition(sim::HeadJoint::kNeckPan, neck_script_(world_.time_s()));
}

void ClosedLoop::Run(double seconds, const std::function<void(const LoopResult&)>& on_frame,
                     const std::function<void()>& on_tick) {
  const int frames = static_cast<int>(seconds * 1000 / kStepsPerFrame + 0.5);
  for (int s = 0; s < frames * kStepsPerFrame; ++s, ++steps_) {
    if (steps_ % kStepsPerFrame == 0) {
      InFlight taken{steps_ + latency_steps_, {}, {}};
      taken.frame = Frame(&taken.left_ids);
      in_flight_.push_back(std::move(taken));
    }
    while (!in_flight_.empty() && in_flight_.front().arrives_at_step <= steps_) {
      delivered_ids_ = in_flight_.front().left_ids;
      const LoopResult result = loop_->OnFrame(in_flight_.front().frame);
      in_flight_.pop_front();
      if (on_frame) on_frame(result);
    }
    Tick();
    if (on_tick) on_tick();
  }
}

}  // namespace gazed::tracking
