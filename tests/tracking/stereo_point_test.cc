// Stereo on the simulated robot's own eyes: the point at the left eye's centre, found by
// matching along the right eye's epipolar band, lies on the fixated object.
#include "tracking/stereo_point.h"

#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "robot_sim/scene.h"
#include "robot_sim/sim_cameras.h"
#include "robot_sim/sim_world.h"

namespace gazed::tracking {
namespace {

// The head turned so both eyes fixate `p` (the torso frame is the world's); its angles.
JointAngles Fixate(sim::SimWorld& world, const Eigen::Vector3d& p) {
  const HeadGeometry geometry;
  JointAngles q{};
  const auto neck = OrientNeck(geometry, q, p);
  At(q, Joint::kNeckPan) = neck[0];
  At(q, Joint::kNeckTilt) = std::min(neck[1], 0.65);  // the eyes tilt the rest of the way
  const EyeAngles eyes = FixateEyes(geometry, q, p);
  At(q, Joint::kEyeTilt) = eyes.tilt;
  // A vergence off by a few degrees, as a gaze that has not converged: stereo must not care.
  At(q, Joint::kLeftEyePan) = eyes.left_pan;
  At(q, Joint::kRightEyePan) = eyes.right_pan + 0.05;
  for (int j = 0; j < sim::kHeadJointCount; ++j) world.SetHeadPosition(static_cast<sim::HeadJoint>(j), q[static_cast<size_t>(j)]);
  world.Step(1200);
  for (int j = 0; j < sim::kHeadJointCount; ++j) q[static_cast<size_t>(j)] = world.head_joint(static_cast<sim::HeadJoint>(j)).q_rad;
  return q;
}

TEST(StereoPointTest, ThePointAtTheLeftFoveaLiesOnTheFixatedObject) {
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0);
  sim::SimWorld world(sim::LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json"));
  sim::SimCameras cameras(world, {});
  const Pinhole camera;
  for (const sim::ObjectTruth& object : world.objects()) {
    if (object.id != "cube" && object.id != "car" && object.id != "ball") continue;
    const Eigen::Vector3d centre = object.X_WorldObject.translation();
    const JointAngles q = Fixate(world, centre);
    const cv::Mat left = cameras.Render(sim::Eye::kLeft).rgb, right = cameras.Render(sim::Eye::kRight).rgb;
    std::string why;
    const std::optional<StereoPoint> point =
        StereoPointAt(camera, HeadGeometry{}, q, left, right, camera.centre(), StereoPointOptions{}, &why);
    ASSERT_TRUE(point.has_value()) << object.id << ": " << why;
    // On the object's visible surface: within its half-size (3.5 cm) and a margin of its centre.
    EXPECT_LT((point->p_Torso - centre).norm(), 0.06) << object.id << " at " << point->p_Torso.transpose();
    EXPECT_GT(point->correlation, 0.8);
  }
}

// A patch that may not grow finds a plain face featureless; the rings round it find the
// face's edges, and their depth, put on the fixated ray, is still on the object.
TEST(StereoPointTest, APlainFaceTakesTheDepthOfItsEdges) {
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0);
  sim::SimWorld world(sim::LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json"));
  sim::SimCameras cameras(world, {});
  const Pinhole camera;
  StereoPointOptions small;
  small.grow_steps = 1;
  int plain = 0;
  for (const sim::ObjectTruth& object : world.objects()) {
    if (object.id != "car" && object.id != "ball") continue;
    const Eigen::Vector3d centre = object.X_WorldObject.translation();
    const JointAngles q = Fixate(world, centre);
    const cv::Mat left = cameras.Render(sim::Eye::kLeft).rgb, right = cameras.Render(sim::Eye::kRight).rgb;
    std::string why;
    plain += !StereoPointAt(camera, HeadGeometry{}, q, left, right, camera.centre(), small, &why);
    const std::optional<StereoPoint> point =
        StereoPointNear(camera, HeadGeometry{}, q, left, right, camera.centre(), small, StereoNearOptions{}, &why);
    ASSERT_TRUE(point.has_value()) << object.id << ": " << why;
    EXPECT_LT((point->p_Torso - centre).norm(), 0.06) << object.id << " at " << point->p_Torso.transpose();
    const Eigen::Vector3d seen = X_TorsoEye(HeadGeometry{}, q, Side::kLeft).inverse() * point->p_Torso;
    EXPECT_LT((camera.Project(seen).value() - camera.centre()).norm(), 0.5) << "on the fixated ray";
    std::printf("%s: matched at (%.0f, %.0f), %.3f m from its centre\n", object.id.c_str(), point->matched_uv.x(),
                point->matched_uv.y(), (point->p_Torso - centre).norm());
  }
  EXPECT_GT(plain, 0) << "at least one face is plain at the small patch";
  StereoNearOptions bad;
  bad.reach_px = 1;
  EXPECT_THROW(StereoPointNear(camera, HeadGeometry{}, JointAngles{}, cv::Mat(240, 320, CV_8UC3), cv::Mat(240, 320, CV_8UC3),
                               camera.centre(), small, bad),
               std::invalid_argument);
}

TEST(StereoPointTest, AFeaturelessPatchHasNoDepthAndBadOptionsAreNamed) {
  const Pinhole camera;
  const cv::Mat flat(240, 320, CV_8UC3, cv::Scalar(90, 90, 90));
  std::string why;
  JointAngles q{};
  At(q, Joint::kNeckTilt) = 0.5;
  EXPECT_FALSE(StereoPointAt(camera, HeadGeometry{}, q, flat, flat, camera.centre(), StereoPointOptions{}, &why));
  EXPECT_NE(why.find("featureless"), std::string::npos) << why;
  EXPECT_FALSE(StereoPointAt(camera, HeadGeometry{}, q, flat, flat, Eigen::Vector2d(2, 2), StereoPointOptions{}, &why));
  EXPECT_NE(why.find("edge"), std::string::npos) << why;
  StereoPointOptions bad;
  bad.min_uniqueness = 2;
  EXPECT_THROW(StereoPointAt(camera, HeadGeometry{}, q, flat, flat, camera.centre(), bad), std::invalid_argument);
  bad.far_m = 0.1;
  try {
    StereoPointAt(camera, HeadGeometry{}, q, flat, flat, camera.centre(), bad);
    FAIL() << "bad options were taken";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("far_m"), std::string::npos) << error.what();
  }
}

// Bars every 14 px, across the whole view: the patch matches as well a bar further along
// the epipolar line, so no depth is given rather than a guess.
TEST(StereoPointTest, ARepeatedTextureAlongTheLineIsAmbiguous) {
  const Pinhole camera;
  cv::Mat bars(240, 320, CV_8UC3);
  for (int x = 0; x < bars.cols; ++x) bars.col(x).setTo(cv::Scalar::all(x % 14 < 7 ? 60 : 180));
  JointAngles q{};
  At(q, Joint::kNeckTilt) = 0.5;
  std::string why;
  EXPECT_FALSE(StereoPointAt(camera, HeadGeometry{}, q, bars, bars, camera.centre(), StereoPointOptions{}, &why));
  EXPECT_NE(why.find("as well in two places"), std::string::npos) << why;
  StereoPointOptions lenient;
  lenient.min_uniqueness = 0;  // then the best of equals is taken
  why.clear();
  StereoPointAt(camera, HeadGeometry{}, q, bars, bars, camera.centre(), lenient, &why);
  EXPECT_EQ(why.find("two places"), std::string::npos) << why;
}

}  // namespace
}  // namespace gazed::tracking
