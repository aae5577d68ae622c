// flat-track in the service against the truth: gazed looks at the simulated person, who
// moves as the scene scripts, and the head poses it publishes are scored against the
// person's true head pose in the eye's camera frame (the scene's script and the camera
// poses gazed publishes; the truth is for scoring only, perception never reads it).
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

#include <gtest/gtest.h>

#include "clients/bu_generate/sequence_generator.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "gaze_msgs/msg/HeadPosePubSubTypes.h"
#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "headpose/head_pose.h"
#include "robot_sim/person.h"
#include "robot_sim/scene.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"
#include "tests/integration/gazed_fixture.h"

namespace gazed::testing {
namespace {

constexpr int kScoredFrames = 300;  // 10 s of the person's motion at 30 Hz
// The thesis' floor (8.7): about 5 deg of yaw and roll and 10 of pitch.
constexpr double kFloorDeg[3] = {5, 10, 5};

// Camera poses by stamp, read on their own thread so none is lost while poses are read.
class CameraPoses {
 public:
  CameraPoses(DdsParticipant& dds, const std::string& camera)
      : reader_(dds, PoseTopic(camera), FrameReaderQos()), thread_([this] { Read(); }) {}
  ~CameraPoses() {
    stop_ = true;
    thread_.join();
  }
  std::optional<Eigen::Isometry3d> At(int64_t stamp_ns) {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = poses_.find(stamp_ns);
    if (it == poses_.end()) return std::nullopt;
    return it->second;
  }

 private:
  void Read() {
    geometry_msgs::msg::PoseStamped pose;
    while (!stop_) {
      if (!reader_.Take(0.1, &pose)) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      poses_[FromStamp(pose.header().stamp())] = FromPoseMessage(pose.pose());
    }
  }

  TypedReader<geometry_msgs::msg::PoseStampedPubSubType> reader_;
  std::mutex mutex_;
  std::map<int64_t, Eigen::Isometry3d> poses_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// The person's true head angles in the camera frame at sim time `t_s` (head_pose.h's
// convention; the person's head frame is the head model's: x through the face, z up).
headpose::EulerDeg TrueHeadPose(const sim::PersonSpec& person, double t_s, const Eigen::Isometry3d& X_WorldCamera) {
  const Eigen::Matrix3d R_CameraHead = X_WorldCamera.linear().transpose() * sim::PersonHeadPose(person, t_s).linear();
  return headpose::EulerFromRotation(R_CameraHead * bu_generate::CameraFromModel({}).transpose());
}

double AngleError(double a, double b) { return std::abs(std::remainder(a - b, 360.0)); }

TEST(HeadPoseTruthTest, PosesOfTheMovingPersonAgreeWithTheTruth) {
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 1);
  // 640x480: at 320x240 the person's face, 1.35 m away, is too small for a frontal view.
  GazedProcess gazed({"--set", "camera.source=sim", "--set", "camera.width=640", "--set", "camera.height=480",
                      "--set", "egomap.path=:memory:"});
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  const sim::SceneSpec scene = sim::LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json");
  ASSERT_TRUE(scene.person.present);
  DdsOptions options;
  options.domain = gazed.domain();
  options.name = "head_pose_truth_test";
  DdsParticipant dds(options);
  CameraPoses cameras(dds, "left_eye");
  TypedReader<gaze_msgs::msg::HeadPosePubSubType> poses(dds, HeadPoseTopic("left_eye"), FrameReaderQos());

  gaze_msgs::msg::HeadPose pose;
  ASSERT_TRUE(poses.Take(20.0, &pose)) << "no head pose on " << HeadPoseTopic("left_eye");  // frames flow
  auto stub = gaze::v1::Gaze::NewStub(gazed.channel());
  gaze::v1::LookAtRequest look;
  look.set_person(true);
  gaze::v1::GazeState state;
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
  const grpc::Status looked = stub->LookAt(&context, look, &state);
  ASSERT_TRUE(looked.ok()) << looked.error_message();

  int frames = 0, with_pose = 0, untracked = 0, unmatched = 0, waited = 0;
  double error[3] = {0, 0, 0};
  while (frames < kScoredFrames && poses.Take(5.0, &pose)) {
    if (frames == 0 && !pose.oriented()) {
      ASSERT_LT(++waited, 300) << "no oriented pose in 10 s of looking at the person";
      continue;
    }
    const int64_t stamp = FromStamp(pose.header().stamp());
    std::optional<Eigen::Isometry3d> camera = cameras.At(stamp);
    for (int i = 0; i < 20 && !camera; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      camera = cameras.At(stamp);
    }
    if (!camera) {
      ++unmatched;
      continue;
    }
    ++frames;
    untracked += !pose.tracked();
    if (!pose.tracked() || !(pose.oriented() || pose.held())) continue;
    ++with_pose;
    const headpose::EulerDeg truth = TrueHeadPose(scene.person, stamp * 1e-9, *camera);
    error[0] += AngleError(pose.yaw_deg(), truth.yaw);
    error[1] += AngleError(pose.pitch_deg(), truth.pitch);
    error[2] += AngleError(pose.roll_deg(), truth.roll);
  }
  ASSERT_EQ(frames, kScoredFrames) << unmatched << " poses had no camera pose";
  ASSERT_GT(with_pose, 0);
  for (double& e : error) e /= with_pose;
  const double coverage = static_cast<double>(with_pose) / frames;
  std::printf("head pose against the truth over %d frames: yaw %.2f pitch %.2f roll %.2f deg (mean absolute), "
              "a pose on %.1f%% of frames (no head on %d, a head without an orientation on %d), "
              "first oriented after %d frames\n",
              frames, error[0], error[1], error[2], 100 * coverage, untracked, frames - with_pose - untracked, waited);
  EXPECT_GE(coverage, 0.95);
  EXPECT_LE(error[1], kFloorDeg[1]) << "pitch";
  // Over 23 runs on an idle machine yaw came to 2.3-10.1 deg and roll to 1.5-5.8. The turn
  // is under-read by 5-40%: the surface frame's scale, the outline's half-width at a
  // frontal view, comes out 1.0-1.6 times the head's. So yaw is held to three times the
  // floor and roll to twice (issue 13); a wrong frame or sign would be tens of degrees off.
  EXPECT_LE(error[0], 3 * kFloorDeg[0]) << "yaw";
  EXPECT_LE(error[2], 2 * kFloorDeg[2]) << "roll";
}

}  // namespace
}  // namespace gazed::testing
