#include "service/dds/dds_messages.h"

#include <opencv2/core.hpp>

#include <gtest/gtest.h>

#include "gaze_msgs/msg/StatusPubSubTypes.h"
#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/base/version.h"
#include "service/dds/topics.h"

namespace gazed {
namespace {

TEST(DdsMessagesTest, StampsRoundTripIncludingBeforeTheEpoch) {
  for (int64_t ns : {int64_t{0}, int64_t{1'765'000'000'123'456'789}, int64_t{-1},
                     int64_t{-1'500'000'000}}) {
    const auto stamp = ToStamp(ns);
    EXPECT_LT(stamp.nanosec(), 1'000'000'000u);
    EXPECT_EQ(FromStamp(stamp), ns);
  }
  EXPECT_EQ(ToStamp(-1).sec(), -1);
  EXPECT_EQ(ToStamp(-1).nanosec(), 999'999'999u);
}

TEST(DdsMessagesTest, ImageIsRos2Rgb8WithTightRows) {
  Frame frame;
  cv::Mat wide(4, 10, CV_8UC3);
  cv::randu(wide, 0, 255);
  frame.rgb = wide.colRange(2, 7);  // not continuous: rows must be packed
  frame.stamp_ns = 42'000'000'007;
  sensor_msgs::msg::Image image;
  ToImageMessage(frame, "left_eye_optical_frame", &image);
  EXPECT_EQ(image.encoding(), "rgb8");
  EXPECT_EQ(image.width(), 5u);
  EXPECT_EQ(image.height(), 4u);
  EXPECT_EQ(image.step(), 15u);
  EXPECT_EQ(image.is_bigendian(), 0);
  EXPECT_EQ(image.header().frame_id(), "left_eye_optical_frame");
  EXPECT_EQ(FromStamp(image.header().stamp()), frame.stamp_ns);
  ASSERT_EQ(image.data().size(), 60u);
  const cv::Mat view(4, 5, CV_8UC3, image.data().data(), 15);
  EXPECT_EQ(cv::norm(view, frame.rgb, cv::NORM_L1), 0);
}

TEST(DdsMessagesTest, PosesRoundTrip) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Eigen::Vector3d(0.1, -0.2, 1.3));
  X.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const auto message = ToPoseMessage(X, 42, "world");
  EXPECT_EQ(FromStamp(message.header().stamp()), 42);
  EXPECT_EQ(message.header().frame_id(), "world");
  EXPECT_TRUE(FromPoseMessage(message.pose()).isApprox(X, 1e-12));
}

TEST(DdsMessagesTest, HeadPoseCarriesEveryFlag) {
  headpose::HeadPoseEstimate e;
  e.tracked = true;
  e.held = true;
  e.euler = {12, -3, 4};
  e.coords = {160, 120, 35, 0.1, -0.2, 0.3};
  e.position = Eigen::Vector3d(0.5, -0.1, 9.8);
  e.confidence = 0.25;
  const gaze_msgs::msg::HeadPose m = ToHeadPoseMessage(e, {{101.5f, 80, -1}, {120, 82.25f, 1}}, 42, "camera_optical_frame");
  EXPECT_EQ(FromStamp(m.header().stamp()), 42);
  EXPECT_TRUE(m.tracked());
  EXPECT_FALSE(m.oriented());
  EXPECT_FALSE(m.reinitialised());
  EXPECT_TRUE(m.held());
  EXPECT_EQ(m.yaw_deg(), 12);
  EXPECT_EQ(m.pitch_deg(), -3);
  EXPECT_EQ(m.roll_deg(), 4);
  EXPECT_EQ(m.flat_track().sy(), 0.3);
  EXPECT_EQ(m.z(), 9.8);
  EXPECT_EQ(m.confidence(), 0.25);
  ASSERT_EQ(m.points().size(), 2u);
  EXPECT_EQ(m.points()[0].u(), 101.5f);
  EXPECT_EQ(m.points()[0].side(), -1);
  EXPECT_EQ(m.points()[1].v(), 82.25f);
  EXPECT_EQ(m.points()[1].side(), 1);
}

TEST(DdsMessagesTest, TypeAndTopicNamesAreWhatRos2Expects) {
  // rmw_fastrtps maps sensor_msgs/msg/Image to this DDS type name and /x to topic rt/x.
  EXPECT_STREQ(sensor_msgs::msg::ImagePubSubType().getName(), "sensor_msgs::msg::dds_::Image_");
  EXPECT_STREQ(gaze_msgs::msg::StatusPubSubType().getName(), "gaze_msgs::msg::dds_::Status_");
  EXPECT_EQ(ImageTopic("left_eye"), "rt/gazed/left_eye/image_raw");
  EXPECT_EQ(OpticalFrameId("left_eye"), "left_eye_optical_frame");
  EXPECT_STREQ(geometry_msgs::msg::PoseStampedPubSubType().getName(), "geometry_msgs::msg::dds_::PoseStamped_");
  EXPECT_EQ(PoseTopic("left_eye"), "rt/gazed/left_eye/pose");
}

TEST(DdsMessagesTest, HeartbeatListsOnlyRunningModules) {
  StatusSnapshot snapshot;
  snapshot.frames_processed = 12;
  snapshot.modules = {{"camera", ModuleState::kRunning, ""}, {"dds", ModuleState::kFailed, "x"}};
  snapshot.cameras = {CameraReport{"test_scene", 320, 240, 30, "t", "f"}};
  const auto status = ToStatusMessage(snapshot, 5);
  EXPECT_EQ(status.version(), kVersion);
  EXPECT_EQ(status.frames_processed(), 12u);
  EXPECT_EQ(status.modules(), std::vector<std::string>{"camera"});
  EXPECT_EQ(status.camera_source(), "test_scene");
  EXPECT_EQ(FromStamp(status.header().stamp()), 5);
}

}  // namespace
}  // namespace gazed
