// The gaze state goes out twice, on DDS (rt/gazed/gaze/state) and over gRPC (GetGaze,
// LookAt): the two must say the same thing field for field.
#include <gtest/gtest.h>

#include "common/units.h"
#include "service/grpc/gaze_state_proto.h"
#include "service/stages/gaze_snapshot.h"

namespace gazed {
namespace {

GazeSnapshot EveryFieldDistinct() {
  GazeSnapshot s;
  s.time_s = 12.5;
  for (size_t j = 0; j < s.q.size(); ++j) s.q[j] = 0.1 * static_cast<double>(j + 1);
  s.mode = tracking::GazeMode::kFixate;
  s.eyes_done = false;
  s.neck_done = true;
  s.fixation_Torso = {0.4, -0.2, 1.1};
  s.gaze = {Rad(12), Rad(-7)};
  s.target = "motion-3";
  s.tracker_state = tracking::TrackerState::kSlipping;
  s.target_px = {101.5, 77.25};
  s.eye_trajectory_s = 0.05;
  s.neck_trajectory_s = 0.4;
  s.vor_gain = 0.9;
  return s;
}

TEST(GazeStateMappingTest, DdsAndGrpcCarryTheSameFields) {
  const GazeSnapshot s = EveryFieldDistinct();
  const gaze_msgs::msg::GazeState dds = ToGazeStateMessage(s, 1'000'000'123);
  gaze::v1::GazeState grpc;
  ToGazeStateProto(s, &grpc);

  ASSERT_EQ(dds.joint_name().size(), static_cast<size_t>(grpc.joint_name_size()));
  ASSERT_EQ(dds.joint_position().size(), static_cast<size_t>(grpc.joint_position_rad_size()));
  for (int j = 0; j < grpc.joint_name_size(); ++j) {
    EXPECT_EQ(dds.joint_name()[static_cast<size_t>(j)], grpc.joint_name(j));
    EXPECT_EQ(dds.joint_position()[static_cast<size_t>(j)], grpc.joint_position_rad(j));
    EXPECT_EQ(grpc.joint_position_rad(j), s.q[static_cast<size_t>(j)]);
  }
  EXPECT_EQ(grpc.joint_name(0), "head/neck_pan");
  EXPECT_EQ(dds.mode(), grpc.mode());
  EXPECT_EQ(grpc.mode(), "fixate");
  EXPECT_EQ(dds.eyes_done(), grpc.eyes_done());
  EXPECT_EQ(dds.neck_done(), grpc.neck_done());
  EXPECT_EQ(dds.fixation_x(), grpc.fixation_x());
  EXPECT_EQ(dds.fixation_y(), grpc.fixation_y());
  EXPECT_EQ(dds.fixation_z(), grpc.fixation_z());
  EXPECT_DOUBLE_EQ(grpc.gaze_azimuth_deg(), 12);
  EXPECT_EQ(dds.gaze_azimuth_deg(), grpc.gaze_azimuth_deg());
  EXPECT_EQ(dds.gaze_elevation_deg(), grpc.gaze_elevation_deg());
  EXPECT_EQ(dds.target(), grpc.target());
  EXPECT_EQ(dds.tracker_state(), grpc.tracker_state());
  EXPECT_EQ(grpc.tracker_state(), "slipping");
  EXPECT_EQ(dds.target_u(), grpc.target_u());
  EXPECT_EQ(dds.target_v(), grpc.target_v());
  EXPECT_EQ(grpc.time_s(), s.time_s);
  EXPECT_EQ(dds.header().frame_id(), "torso");
  EXPECT_EQ(grpc.params().vor_gain(), s.vor_gain);
  EXPECT_EQ(grpc.params().eye_trajectory_s(), s.eye_trajectory_s);
  EXPECT_EQ(grpc.params().neck_trajectory_s(), s.neck_trajectory_s);
}

// A field added to gRPC's GazeState fails here until the test, and the DDS message beside
// it, are given it too.
TEST(GazeStateMappingTest, EveryGrpcFieldIsCompared) {
  EXPECT_EQ(gaze::v1::GazeState::descriptor()->field_count(), 16);
  EXPECT_EQ(gaze::v1::GazeParams::descriptor()->field_count(), 3);
}

}  // namespace
}  // namespace gazed
