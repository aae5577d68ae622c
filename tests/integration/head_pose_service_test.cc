// flat-track in the service: gazed plays a generated BU-layout sequence as its camera and
// serves the head pose over gRPC (latest and streamed) and DDS.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "clients/bu_generate/sequence_generator.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "gaze_msgs/msg/HeadPosePubSubTypes.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/topics.h"
#include "tests/integration/gazed_fixture.h"

namespace gazed::testing {
namespace {

namespace fs = std::filesystem;

class HeadPoseServiceTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 1);
    dir_ = fs::temp_directory_path() / ("head_pose_service_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    const render::HeadModel model;
    const auto catalogue = render::LoadFaceCatalogue(render::DefaultFaceCatalogue());
    const cv::Mat texture = render::LoadHeadTexture(render::FindFace(catalogue, "grace_hopper", ""), model);
    bu_generate::SequenceOptions options;
    options.frames = 60;
    bu_generate::WriteSequence(dir_.string(), "jam1", options, model, texture);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static std::vector<std::string> VideoArgs() {
    return {"--set", "camera.source=video", "--set", "camera.video_path=" + (dir_ / "jam1.avi").string(),
            "--set", "camera.fov_deg=50"};
  }

  static fs::path dir_;
};
fs::path HeadPoseServiceTest::dir_;

// The next `count` poses of StreamHeadPose, and how the stream finished in `finished`.
std::vector<gaze::v1::HeadPose> StreamPoses(gaze::v1::Gaze::Stub& stub, int count, grpc::Status* finished) {
  grpc::ClientContext context;
  gaze::v1::StreamHeadPoseRequest request;
  request.set_max_poses(count);
  auto reader = stub.StreamHeadPose(&context, request);
  std::vector<gaze::v1::HeadPose> poses;
  for (gaze::v1::HeadPose pose; reader->Read(&pose);) poses.push_back(pose);
  *finished = reader->Finish();
  return poses;
}

TEST_F(HeadPoseServiceTest, PosesComeOverGrpcAndDdsAtFrameRate) {
  GazedProcess gazed(VideoArgs());
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  DdsOptions dds_options;
  dds_options.domain = gazed.domain();
  dds_options.name = "head_pose_service_test";
  DdsParticipant dds(dds_options);
  TypedReader<gaze_msgs::msg::HeadPosePubSubType> poses(dds, HeadPoseTopic("camera"), FrameReaderQos());
  auto stub = gaze::v1::Gaze::NewStub(gazed.channel());

  gaze::v1::HeadPose latest;
  grpc::Status status;
  for (int attempt = 0; attempt < 100; ++attempt) {
    grpc::ClientContext context;
    status = stub->GetHeadPose(&context, {}, &latest);
    if (status.error_code() != grpc::StatusCode::UNAVAILABLE) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_EQ(latest.camera(), "camera");
  EXPECT_GT(latest.stamp().seconds(), 0);

  grpc::Status finished;
  int received = 0, tracked = 0;
  uint64_t previous = 0;
  for (const gaze::v1::HeadPose& pose : StreamPoses(*stub, 90, &finished)) {
    if (received > 0) {
      EXPECT_GT(pose.frame_sequence(), previous) << "one pose per frame, in order";
    }
    previous = pose.frame_sequence();
    tracked += pose.tracked();
    EXPECT_GE(pose.confidence(), 0);
    EXPECT_LE(pose.confidence(), 1);
    ++received;
  }
  EXPECT_TRUE(finished.ok());
  EXPECT_EQ(received, 90);
  EXPECT_GT(tracked, 0) << "a head is in every frame; flat-track should find it";

  const Completed follow =
      testing::Run({GAZECTL_BINARY, "--address", gazed.address(), "headpose", "--follow", "3"});
  EXPECT_EQ(follow.exit_code, 0) << follow.err;
  EXPECT_EQ(std::count(follow.out.begin(), follow.out.end(), '\n'), 3) << follow.out;
  EXPECT_EQ(follow.out.rfind("camera frame ", 0), 0u) << follow.out;

  gaze_msgs::msg::HeadPose message;
  ASSERT_TRUE(poses.Take(10.0, &message)) << "no head pose on " << HeadPoseTopic("camera");
  EXPECT_EQ(message.header().frame_id(), "camera_optical_frame");
}

TEST_F(HeadPoseServiceTest, UnknownCamerasAreNotFoundWithTheFix) {
  GazedProcess gazed(VideoArgs());
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  auto stub = gaze::v1::Gaze::NewStub(gazed.channel());
  grpc::ClientContext context;
  gaze::v1::GetHeadPoseRequest request;
  request.set_camera("left_eye");
  gaze::v1::HeadPose pose;
  const grpc::Status status = stub->GetHeadPose(&context, request, &pose);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::NOT_FOUND);
  EXPECT_NE(status.error_message().find("it runs on 'camera'"), std::string::npos) << status.error_message();
  const Completed gazectl =
      testing::Run({GAZECTL_BINARY, "--address", gazed.address(), "headpose", "--camera", "left_eye"});
  EXPECT_EQ(gazectl.exit_code, 1);
  EXPECT_NE(gazectl.err.find("answered NOT_FOUND (UNKNOWN_CAMERA, field camera): "), std::string::npos) << gazectl.err;

  GazedProcess without(std::vector<std::string>{"--set", "headpose.camera=none"});
  ASSERT_TRUE(without.serving()) << without.process().Stderr();
  grpc::ClientContext none_context;
  EXPECT_EQ(gaze::v1::Gaze::NewStub(without.channel())->GetHeadPose(&none_context, {}, &pose).error_code(),
            grpc::StatusCode::NOT_FOUND);
}

// The landmark baseline and the fused filter serve the same API as flat-track.
TEST_F(HeadPoseServiceTest, EachTrackerServesOrientedPoses) {
  for (const std::string tracker : {"landmarks", "fused"}) {
    std::vector<std::string> args = VideoArgs();
    args.insert(args.end(), {"--set", "headpose.tracker=" + tracker});
    GazedProcess gazed(args);
    ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
    auto stub = gaze::v1::Gaze::NewStub(gazed.channel());
    grpc::Status finished;
    int received = 0, oriented = 0;
    for (const gaze::v1::HeadPose& pose : StreamPoses(*stub, 30, &finished)) {
      ++received;
      oriented += pose.oriented();
      EXPECT_TRUE(std::isfinite(pose.yaw_deg()) && std::isfinite(pose.pitch_deg()) && std::isfinite(pose.roll_deg()));
      EXPECT_LT(std::abs(pose.yaw_deg()), 60) << tracker << ": the generated head turns at most 40 deg";
    }
    EXPECT_TRUE(finished.ok()) << tracker;
    EXPECT_EQ(received, 30) << tracker;
    EXPECT_GE(oriented, 20) << tracker << ": a head is in every frame";
    const Completed status = testing::Run({GAZECTL_BINARY, "--address", gazed.address(), "status"});
    EXPECT_NE(status.out.find(tracker + " on camera"), std::string::npos) << status.out;
  }
}

// gazed on a test scene with `setting`, which must stop it at startup with `message`.
void ExpectStartupError(const std::string& setting, const std::string& message) {
  const Completed run = testing::Run({GAZED_BINARY, "--set", setting, "--grpc-address",
                                      "127.0.0.1:" + std::to_string(FreePort()), "--dds-domain",
                                      std::to_string(PrivateDomain()), "--set", "camera.source=test_scene"});
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
}

TEST(HeadPoseConfigTest, AnUnknownTrackerStopsStartupNamingTheChoices) {
  ExpectStartupError("headpose.tracker=openface", "headpose.tracker: 'openface' is not flat-track, landmarks or fused");
}

TEST(HeadPoseConfigTest, AHeadPoseCameraThatIsNotACameraStopsStartup) {
  ExpectStartupError("headpose.camera=nope", "headpose.camera: 'nope' is not a camera (cameras: camera; or none)");
}

}  // namespace
}  // namespace gazed::testing
