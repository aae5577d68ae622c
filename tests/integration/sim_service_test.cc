// gazed on its embedded default, the simulated robot: both eyes stream over DDS stamped
// with sim time, and clients drive the clock in lock-step over gRPC.
#include <gtest/gtest.h>

#include "gaze/v1/gaze.grpc.pb.h"
#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"
#include "tests/integration/gazed_fixture.h"

namespace gazed::testing {
namespace {

class SimServiceTest : public ::testing::Test {
 protected:
  template <typename Request>
  using Call = grpc::Status (gaze::v1::Gaze::Stub::*)(grpc::ClientContext*, const Request&,
                                                       gaze::v1::SimClock*);

  template <typename Request>
  grpc::Status Clock(GazedProcess& gazed, Call<Request> call, const Request& request,
                     gaze::v1::SimClock* clock) {
    auto stub = gaze::v1::Gaze::NewStub(gazed.channel());
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(30));
    return ((*stub).*call)(&context, request, clock);
  }
};

TEST_F(SimServiceTest, LockStepClockAndBothEyesOverDds) {
  GazedProcess gazed({"--set", "camera.source=sim", "--set", "sim.mode=paused"});
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  gaze::v1::SimClock clock;
  ASSERT_TRUE(Clock(gazed, &gaze::v1::Gaze::Stub::GetSimClock, gaze::v1::GetSimClockRequest(), &clock).ok());
  EXPECT_TRUE(clock.paused());
  EXPECT_EQ(clock.physics_steps(), 0u) << "paused mode starts at t = 0 and waits";
  EXPECT_EQ(clock.mode(), "paused");

  DdsOptions options;
  options.domain = gazed.domain();
  options.name = "sim_service_test";
  DdsParticipant dds(options);
  TypedReader<sensor_msgs::msg::ImagePubSubType> left(dds, ImageTopic("left_eye"), FrameReaderQos());
  TypedReader<sensor_msgs::msg::ImagePubSubType> right(dds, ImageTopic("right_eye"), FrameReaderQos());
  TypedReader<geometry_msgs::msg::PoseStampedPubSubType> left_pose(dds, PoseTopic("left_eye"), FrameReaderQos());
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while ((left.matched_writers() == 0 || right.matched_writers() == 0 || left_pose.matched_writers() == 0) &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }

  gaze::v1::StepSimRequest step;
  step.set_steps(100);  // 0.1 s: frames at 33, 66 and 99 ms of sim time
  ASSERT_TRUE(Clock(gazed, &gaze::v1::Gaze::Stub::StepSim, step, &clock).ok());
  EXPECT_EQ(clock.physics_steps(), 100u);
  EXPECT_NEAR(clock.sim_time_s(), 0.1, 1e-9);
  sensor_msgs::msg::Image image;
  for (auto* reader : {&left, &right}) {
    std::vector<int64_t> stamps;
    while (reader->Take(5.0, &image)) {
      stamps.push_back(FromStamp(image.header().stamp()));
      if (stamps.size() == 3) break;
    }
    ASSERT_EQ(stamps.size(), 3u);
    EXPECT_EQ(stamps, (std::vector<int64_t>{33'000'000, 66'000'000, 99'000'000}));
    EXPECT_EQ(image.width(), 320u);
    EXPECT_EQ(image.encoding(), "rgb8");
  }
  EXPECT_EQ(image.header().frame_id(), "right_eye_optical_frame");
  // Each frame's camera pose, with the frame's stamp: the left eye, ~1.3 m up, looking down.
  geometry_msgs::msg::PoseStamped pose;
  for (int64_t stamp : {33'000'000, 66'000'000, 99'000'000}) {
    ASSERT_TRUE(left_pose.Take(5.0, &pose));
    EXPECT_EQ(FromStamp(pose.header().stamp()), stamp);
    EXPECT_EQ(pose.header().frame_id(), "world");
    const Eigen::Isometry3d X_WorldCamera = FromPoseMessage(pose.pose());
    EXPECT_NEAR(X_WorldCamera.translation().z(), 1.27, 0.1);
    EXPECT_GT(X_WorldCamera.translation().y(), 0) << "the left eye is on the robot's left";
    EXPECT_LT(X_WorldCamera.linear().col(2).z(), -0.5) << "its optical axis points down at the table";
  }

  step.set_steps(0);
  grpc::Status status = Clock(gazed, &gaze::v1::Gaze::Stub::StepSim, step, &clock);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(status.error_message(), "steps: 0 is outside [1, 100000]");

  ASSERT_TRUE(Clock(gazed, &gaze::v1::Gaze::Stub::ResumeSim, gaze::v1::ResumeSimRequest(), &clock).ok());
  EXPECT_FALSE(clock.paused());
  step.set_steps(10);
  status = Clock(gazed, &gaze::v1::Gaze::Stub::StepSim, step, &clock);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_EQ(status.error_message(), "the simulation is running: pause it before stepping");

  ASSERT_TRUE(Clock(gazed, &gaze::v1::Gaze::Stub::PauseSim, gaze::v1::PauseSimRequest(), &clock).ok());
  ASSERT_TRUE(Clock(gazed, &gaze::v1::Gaze::Stub::ResetSim, gaze::v1::ResetSimRequest(), &clock).ok());
  EXPECT_EQ(clock.physics_steps(), 0u);
  EXPECT_EQ(clock.sim_time_s(), 0);
}

TEST_F(SimServiceTest, NoSimClockWithoutASimulatedRobot) {
  GazedProcess gazed;  // the generated test scene
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  gaze::v1::SimClock clock;
  const grpc::Status status =
      Clock(gazed, &gaze::v1::Gaze::Stub::PauseSim, gaze::v1::PauseSimRequest(), &clock);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_EQ(status.error_message(),
            "no sim clock: the robot is not simulated in this process (camera.source = sim has one)");
}

}  // namespace
}  // namespace gazed::testing
