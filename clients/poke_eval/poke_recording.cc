#include "clients/poke_eval/poke_recording.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "robot_sim/scripted_poke.h"
#include "robot_sim/sim_cameras.h"
#include "robot_sim/sim_world.h"
#include "tracking/arm_geometry.h"
#include "tracking/head_geometry.h"

namespace gazed::poke_eval {
namespace {

sim::ObjectTruth Target(const sim::SimWorld& world, const std::string& id) {
  for (const sim::ObjectTruth& o : world.objects()) {
    if (o.id == id) return o;
  }
  throw std::runtime_error("no object '" + id + "' in the poke scene");
}

constexpr double kNeckTiltReach = 0.65;  // rad: inside the neck's 40 deg

// Neck and eyes turned so both eyes fixate `p_World` (the torso frame is the world's).
void Fixate(sim::SimWorld& world, const Eigen::Vector3d& p_World) {
  const tracking::HeadGeometry geometry;
  tracking::JointAngles q{};
  const auto neck = tracking::OrientNeck(geometry, q, p_World);
  At(q, tracking::Joint::kNeckPan) = neck[0];
  At(q, tracking::Joint::kNeckTilt) = std::min(neck[1], kNeckTiltReach);  // the eyes tilt the rest of the way
  const tracking::EyeAngles eyes = tracking::FixateEyes(geometry, q, p_World);
  At(q, tracking::Joint::kEyeTilt) = eyes.tilt;
  At(q, tracking::Joint::kLeftEyePan) = eyes.left_pan;
  At(q, tracking::Joint::kRightEyePan) = eyes.right_pan;
  for (int j = 0; j < sim::kHeadJointCount; ++j) world.SetHeadPosition(static_cast<sim::HeadJoint>(j), q[static_cast<size_t>(j)]);
}

double Direction(PokeAction action) {
  switch (action) {
    case PokeAction::kPushAway: return 0;
    case PokeAction::kSideTapLeft: return M_PI / 2;
    case PokeAction::kSideTapRight: return -M_PI / 2;
  }
  return 0;
}

// The arm whose shoulder is on the side the flipper comes from, so that it does not reach
// across the object and hide it from the eye; the other if that one falls short of the
// end of the sweep (ScriptedPoke's: 8 cm past the object's centre) and the other less so.
sim::Arm ArmFor(const Eigen::Vector3d& object_W, double direction_rad) {
  const Eigen::Vector3d d(std::cos(direction_rad), std::sin(direction_rad), 0);
  const tracking::ArmGeometry geometry;
  const auto short_m = [&](tracking::ArmSide side) {
    double error_m = 0;
    tracking::SolveReach(geometry, side, object_W + 0.08 * d, tracking::ArmAngles{}, &error_m);
    return error_m;
  };
  const bool left = std::abs(d.y()) > 0.5 ? d.y() < 0 : object_W.y() >= 0;
  const tracking::ArmSide first = left ? tracking::ArmSide::kLeft : tracking::ArmSide::kRight;
  const tracking::ArmSide other = left ? tracking::ArmSide::kRight : tracking::ArmSide::kLeft;
  constexpr double kReachToleranceM = 0.01;
  const double first_short_m = short_m(first);
  const bool swap = first_short_m > kReachToleranceM && short_m(other) < first_short_m;
  return (swap ? other : first) == tracking::ArmSide::kLeft ? sim::Arm::kLeft : sim::Arm::kRight;
}

// What a camera adds: noise, and JPEG's blocks (cv::theRNG, seeded per poke).
cv::Mat Camera(const cv::Mat& rgb, const RecordingOptions& options) {
  cv::Mat noise(rgb.size(), CV_16SC3), noisy, out;
  cv::randn(noise, 0, options.noise_sigma);
  rgb.convertTo(noisy, CV_16SC3);
  noisy += noise;
  noisy.convertTo(out, CV_8UC3);
  if (options.jpeg_quality > 0) {
    std::vector<uchar> bytes;
    // Encoded as if BGR: the order round-trips, but chroma is subsampled on swapped
    // channels, a small difference from a real camera's JPEG.
    cv::imencode(".jpg", out, bytes, {cv::IMWRITE_JPEG_QUALITY, options.jpeg_quality});
    out = cv::imdecode(bytes, cv::IMREAD_COLOR);
  }
  return out;
}

}  // namespace

const char* PokerName(Poker poker) { return poker == Poker::kRobot ? "robot" : "person"; }

Poker ParsePoker(const std::string& name) {
  for (Poker poker : {Poker::kRobot, Poker::kPerson}) {
    if (name == PokerName(poker)) return poker;
  }
  throw std::invalid_argument("unknown poker '" + name + "' (robot, person)");
}

const char* PokeActionName(PokeAction action) {
  switch (action) {
    case PokeAction::kPushAway: return "push-away";
    case PokeAction::kSideTapLeft: return "side-tap-left";
    case PokeAction::kSideTapRight: return "side-tap-right";
  }
  return "?";
}

RecordedPoke RecordPoke(const PokeScene& scene, PokeAction action, Poker poker, const RecordingOptions& options,
                        uint32_t seed) {
  sim::SceneSpec spec = scene.scene;
  spec.person.present |= poker == Poker::kPerson;  // someone across the table to poke, in every scene
  sim::SimWorld world(spec);
  sim::SimCameras cameras(world, {});
  cv::theRNG().state = seed;
  const sim::ObjectTruth start = Target(world, scene.target);
  Fixate(world, start.X_WorldObject.translation());
  world.Step(static_cast<int>(options.settle_s * 1000));

  RecordedPoke out;
  out.action = action;
  for (size_t i = 0; i < scene.scene.objects.size(); ++i) {
    if (scene.scene.objects[i].id == scene.target) out.target_id = static_cast<uint16_t>(i + 1);
  }
  const sim::Arm arm = ArmFor(start.X_WorldObject.translation(), Direction(action));
  out.arm_id = poker == Poker::kPerson ? sim::kPersonArmTruthId
               : arm == sim::Arm::kLeft ? sim::kLeftArmTruthId
                                        : sim::kRightArmTruthId;
  const Eigen::Vector3d rest = Target(world, scene.target).X_WorldObject.translation();
  const double t0 = world.time_s();
  double next_frame = t0;
  const auto frame = [&] {
    if (world.time_s() + 1e-9 < next_frame) return;
    next_frame += options.frame_period_s;
    const sim::EyeImage image = cameras.Render(sim::Eye::kLeft);
    out.rgb.push_back(Camera(image.rgb, options));
    out.truth_ids.push_back(image.truth_ids);
    const bool moved = (Target(world, scene.target).X_WorldObject.translation() - rest).norm() > 0.001;
    if (moved && out.truth_contact < 0) out.truth_contact = static_cast<int>(out.rgb.size()) - 1;
  };
  if (poker == Poker::kRobot) {
    sim::ScriptedPoke(world, arm, scene.target, Direction(action), frame);
  } else {
    // The person pushes towards the robot; its side-taps go the robot's ways.
    world.PersonPoke(scene.target, action == PokeAction::kPushAway ? M_PI : Direction(action));
    for (int step = 0; step < 1000 && (world.person_poking() || step < 50); ++step) {  // then 0.5 s to settle
      world.Step(10);
      frame();
    }
  }
  out.sim_s = world.time_s() - t0;
  return out;
}

}  // namespace gazed::poke_eval
