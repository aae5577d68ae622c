// The system split across processes: robot-sim serves the simulated robot over DDS,
// gazed (camera.source = remote) and other clients drive it from another process.
#include <signal.h>

#include <gtest/gtest.h>

#include "dds_robot.h"
#include "gazed_fixture.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "topics.h"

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
  sensor_msgs::msg::Image image;
  ASSERT_TRUE(left.Take(10.0, &image)) << "no frame relayed by gazed";
  EXPECT_EQ(image.width(), 320u);
  EXPECT_EQ(image.header().frame_id(), "left_eye_optical_frame");

  // Commands from this process reach the robot in robot-sim; its state comes back.
  DdsRobot robot(dds, 10.0, cv::Size(320, 240));
  robot.SetHeadPosition(sim::HeadJoint::kNeckPan, 0.3);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  double q = 0;
  while (std::chrono::steady_clock::now() < give_up) {
    q = robot.State().head[static_cast<int>(sim::HeadJoint::kNeckPan)].q_rad;
    if (std::abs(q - 0.3) < 0.01) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  EXPECT_NEAR(q, 0.3, 0.01);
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
