// The system split across processes: robot-sim serves the simulated robot over DDS,
// gazed (camera.source = remote) and other clients drive it from another process.
#include <signal.h>

#include <gtest/gtest.h>

#include "gaze/v1/gaze.grpc.pb.h"
#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/dds/topics.h"
#include "service/robot/dds_robot.h"
#include "tests/integration/gazed_fixture.h"

namespace gazed::testing {
namespace {

TEST(RemoteRobotTest, GazedStreamsTheEyesOfARobotInAnotherProcess) {
  const int domain = PrivateDomain();
  Subprocess robot_sim({ROBOT_SIM_BINARY, "--dds-domain", std::to_string(domain)});
  GazedProcess gazed({"--dds-domain", std::to_string(domain), "--set", "camera.source=remote"});
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr() << robot_sim.Stderr();

  DdsOptions options;
  options.domain = domain;
  options.name = "remote_robot_test";
  DdsParticipant dds(options);
  TypedReader<sensor_msgs::msg::ImagePubSubType> left(dds, ImageTopic("left_eye"), FrameReaderQos());
  TypedReader<geometry_msgs::msg::PoseStampedPubSubType> left_pose(dds, PoseTopic("left_eye"), FrameReaderQos());
  sensor_msgs::msg::Image image;
  ASSERT_TRUE(left.Take(10.0, &image)) << "no frame relayed by gazed";
  EXPECT_EQ(image.width(), 320u);
  EXPECT_EQ(image.header().frame_id(), "left_eye_optical_frame");
  // The camera pose crosses the process boundary with its frame.
  geometry_msgs::msg::PoseStamped pose;
  ASSERT_TRUE(left_pose.Take(10.0, &pose)) << "no camera pose relayed by gazed";
  EXPECT_GT(pose.pose().position().z(), 1.0) << "the eye is above the table";

  // gazed's gaze drives the remote head over DDS: a look turns robot-sim's neck.
  gaze::v1::LookAtRequest look;
  look.mutable_direction()->set_azimuth_deg(25);
  look.mutable_direction()->set_elevation_deg(-10);
  gaze::v1::GazeState state;
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
  const grpc::Status status = gaze::v1::Gaze::NewStub(gazed.channel())->LookAt(&context, look, &state);
  ASSERT_TRUE(status.ok()) << status.error_message();
  EXPECT_NEAR(state.gaze_azimuth_deg(), 25, 1.5);
  DdsRobot robot(dds, 10.0, cv::Size(320, 240));
  EXPECT_GT(robot.State().head[static_cast<int>(sim::HeadJoint::kNeckPan)].q_rad, 0.2) << "the neck turned left";

  // Commands from this process reach the robot in robot-sim (gazed leaves the arms
  // alone); its state comes back.
  robot.SetArmPosition(sim::Arm::kLeft, sim::ArmJoint::kElbowPitch, 0.3);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  double q = 0;
  while (std::chrono::steady_clock::now() < give_up) {
    q = robot.State().arms[static_cast<int>(sim::Arm::kLeft)][static_cast<int>(sim::ArmJoint::kElbowPitch)].q_rad;
    if (std::abs(q - 0.3) < 0.02) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_NEAR(q, 0.3, 0.02);
  EXPECT_THROW(robot.SetArmTorque(sim::Arm::kLeft, sim::ArmJoint::kElbowPitch, 1e6), sim::RobotCommandError);

  robot_sim.Signal(SIGTERM);
  const auto code = robot_sim.Wait(std::chrono::seconds(20));
  ASSERT_TRUE(code.has_value());
  EXPECT_EQ(*code, 0) << robot_sim.Stderr();
}

TEST(RemoteRobotTest, NoRobotIsAClearError) {
  const Completed result = testing::Run({GAZED_BINARY, "--dds-domain", std::to_string(PrivateDomain()), "--grpc-address",
                                "127.0.0.1:" + std::to_string(FreePort()), "--set", "camera.source=remote"});
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("no robot on rt/robot/state"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("start robot-sim on the same DDS domain"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace gazed::testing
