// Pixels to torso-frame gaze directions and back, own-motion prediction, triangulation.
#include "tracking/gaze_geometry.h"

#include <random>

#include <gtest/gtest.h>

#include "tracking/head_geometry.h"

namespace gazed::tracking {
namespace {

TEST(GazeGeometryTest, PixelToDirectionAndBackRoundTrips) {
  const Pinhole camera;
  const HeadGeometry geometry;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> angle(-0.5, 0.5), u(0, 319), v(0, 239);
  for (int trial = 0; trial < 100; ++trial) {
    JointAngles q{};
    for (double& a : q) a = angle(random);
    const Eigen::Isometry3d X = X_TorsoEye(geometry, q, Side::kLeft);
    const Eigen::Vector2d uv(u(random), v(random));
    const std::optional<Eigen::Vector2d> back = DirectionToPixel(camera, X, PixelToDirection(camera, X, uv));
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR((*back - uv).norm(), 0, 1e-9);
  }
}

TEST(GazeGeometryTest, TheImageCentreOfAnEyeAtRestLooksStraightAhead) {
  const Pinhole camera;
  const GazeDirection d = PixelToDirection(camera, X_TorsoEye(HeadGeometry(), JointAngles{}, Side::kLeft), camera.centre());
  EXPECT_NEAR(d.azimuth_rad, 0, 1e-12);
  EXPECT_NEAR(d.elevation_rad, 0, 1e-12);
  // A pixel to the right is to the right (negative azimuth); one above is up.
  const Eigen::Isometry3d X = X_TorsoEye(HeadGeometry(), JointAngles{}, Side::kLeft);
  EXPECT_LT(PixelToDirection(camera, X, {300, 119.5}).azimuth_rad, 0);
  EXPECT_GT(PixelToDirection(camera, X, {159.5, 10}).elevation_rad, 0);
}

TEST(GazeGeometryTest, PredictedPixelFollowsAnEyeTurn) {
  const Pinhole camera;
  const HeadGeometry geometry;
  JointAngles before{}, after{};
  At(after, Joint::kLeftEyePan) = 0.1;  // the eye turns left: the world shifts right in the image
  const Eigen::Vector2d uv(160, 120);
  const Eigen::Vector2d predicted = PredictPixel(camera, X_TorsoEye(geometry, before, Side::kLeft),
                                                 X_TorsoEye(geometry, after, Side::kLeft), uv, 1.0);
  EXPECT_NEAR(predicted.x() - uv.x(), camera.fx * std::tan(0.1), 2.0);
  EXPECT_NEAR(predicted.y(), uv.y(), 0.5);
}

// An eye turning right by 5 deg (about its own y axis, which points down): what lay
// straight ahead now lies f tan 5 deg left of the centre.
TEST(GazeGeometryTest, EgoMotionMovesTheViewByTheFocalLengthTimesTheTurnsTangent) {
  const Pinhole camera;
  const Eigen::Isometry3d before = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d after = before;
  after.linear() = Eigen::AngleAxisd(0.0872665, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector2d centre(camera.cx, camera.cy);
  const Eigen::Vector2d ahead = Apply(EgoMotion(camera, before, after), centre);
  EXPECT_NEAR(ahead.x(), centre.x() - camera.fx * std::tan(0.0872665), 1e-6);
  EXPECT_NEAR(ahead.y(), centre.y(), 1e-6);
  EXPECT_TRUE(EgoMotion(camera, before, before).isApprox(Eigen::Matrix3d::Identity()));
}

TEST(GazeGeometryTest, TriangulationRecoversAPoint) {
  const Pinhole camera;
  const HeadGeometry geometry;
  JointAngles q{};
  At(q, Joint::kNeckTilt) = 0.4;
  const Eigen::Isometry3d L = X_TorsoEye(geometry, q, Side::kLeft), R = X_TorsoEye(geometry, q, Side::kRight);
  const Eigen::Vector3d p(0.6, 0.05, 0.85);
  const std::optional<Eigen::Vector3d> found =
      Triangulate(camera, L, *PointToPixel(camera, L, p), R, *PointToPixel(camera, R, p));
  ASSERT_TRUE(found.has_value());
  EXPECT_LT((*found - p).norm(), 1e-9);
  EXPECT_FALSE(Triangulate(camera, L, {160, 120}, L, {160, 120}).has_value()) << "parallel rays";
}

}  // namespace
}  // namespace gazed::tracking
