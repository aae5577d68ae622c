// The eye cameras of the simulated robot: lit images where the camera model says, with a
// matching ground-truth id image.
#include "robot_sim/sim_cameras.h"

#include "robot_sim/person.h"

#include <cstdlib>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace gazed::sim {
namespace {

class SimCamerasTest : public ::testing::Test {
 protected:
  void SetUp() override { setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0); }
};

TEST_F(SimCamerasTest, ObjectPixelsFallWhereTheCameraModelProjectsTheirCentres) {
  SimWorld world(LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json"));
  world.Step(300);
  SimCameras cameras(world, {});
  // Look at each object in turn with the left eye: aim the neck so it is in view.
  const std::vector<ObjectTruth> objects = world.objects();
  int checked = 0;
  for (Eye eye : {Eye::kLeft, Eye::kRight}) {
    const EyeImage image = cameras.Render(eye);
    ASSERT_EQ(image.rgb.type(), CV_8UC3);
    ASSERT_EQ(image.truth_ids.type(), CV_16UC1);
    for (size_t i = 0; i < objects.size(); ++i) {
      if (objects[i].kind != ObjectKind::kBall) continue;  // a ball's centre is its silhouette's
      const cv::Mat mask = image.truth_ids == static_cast<uint16_t>(i + 1);
      ASSERT_GT(cv::countNonZero(mask), 30) << objects[i].id << " not in view of eye " << static_cast<int>(eye);
      const cv::Moments m = cv::moments(mask, true);
      const Eigen::Vector3d p_C = image.X_WorldCamera.inverse() * objects[i].X_WorldObject.translation();
      const Eigen::Vector2d uv = cameras.camera().Project(p_C);
      // The silhouette of a sphere is an ellipse whose centre lies slightly outward of the
      // projected centre; at this size and angle that is well under a pixel.
      EXPECT_NEAR(m.m10 / m.m00, uv.x(), 1.0) << objects[i].id;
      EXPECT_NEAR(m.m01 / m.m00, uv.y(), 1.0) << objects[i].id;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2);
}

TEST_F(SimCamerasTest, EveryObjectIsVisibleAndLitAndTheEyesSeeDifferently) {
  SimWorld world(LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json"));
  world.Step(300);
  SimCameras cameras(world, {});
  const EyeImage left = cameras.Render(Eye::kLeft), right = cameras.Render(Eye::kRight);
  for (size_t i = 0; i < world.objects().size(); ++i) {
    const cv::Mat mask = left.truth_ids == static_cast<uint16_t>(i + 1);
    EXPECT_GT(cv::countNonZero(mask), 30) << world.objects()[i].id;
    const cv::Scalar mean = cv::mean(left.rgb, mask);
    const Eigen::Vector3f rgb = world.scene().objects[i].rgb;
    const int brightest = rgb.x() > rgb.y() ? (rgb.x() > rgb.z() ? 0 : 2) : (rgb.y() > rgb.z() ? 1 : 2);
    for (int c = 0; c < 3; ++c) {
      if (c != brightest) {
        EXPECT_GE(mean[brightest], mean[c]) << world.objects()[i].id << " colour";
      }
    }
  }
  EXPECT_GT(cv::countNonZero(left.truth_ids == kTableTruthId), 5000) << "the table fills the view";
  cv::Mat difference;
  cv::absdiff(left.rgb, right.rgb, difference);
  EXPECT_GT(cv::norm(difference, cv::NORM_L1), 1000) << "the eyes are 7 cm apart";
  EXPECT_NEAR((left.X_WorldCamera.translation() - right.X_WorldCamera.translation()).norm(),
              RobotGeometry::kEyeSeparation, 1e-6);
}

}  // namespace
}  // namespace gazed::sim

namespace gazed::sim {
namespace {

TEST_F(SimCamerasTest, ThePersonsHeadMovesOnItsScriptAndIsSeenWhereItIs) {
  SimWorld world(LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json"));
  ASSERT_TRUE(world.scene().person.present);
  // Look up across the table at the person.
  world.SetHeadPosition(HeadJoint::kNeckTilt, 0.0);
  world.SetHeadPosition(HeadJoint::kHeadTilt, 0.1);
  world.Step(1500);
  SimCameras cameras(world, {});
  const EyeImage image = cameras.Render(Eye::kLeft);
  const Eigen::Isometry3d X_WorldHead = world.X_WorldPersonHead();
  EXPECT_TRUE(X_WorldHead.isApprox(PersonHeadPose(world.scene().person, world.time_s())));
  const cv::Mat mask = image.truth_ids == kPersonHeadTruthId;
  ASSERT_GT(cv::countNonZero(mask), 200) << "the head is in view";
  const cv::Moments m = cv::moments(mask, true);
  const Eigen::Vector2d uv =
      cameras.camera().Project(image.X_WorldCamera.inverse() * X_WorldHead.translation());
  // An ellipsoid's silhouette centre is within a pixel or two of its projected centre here.
  EXPECT_NEAR(m.m10 / m.m00, uv.x(), 2.0);
  EXPECT_NEAR(m.m01 / m.m00, uv.y(), 2.0);
  // Its face (+x of the head frame) looks at the robot, give or take the scripted motion.
  EXPECT_LT(X_WorldHead.linear().col(0).x(), -0.7);
  world.Step(2000);
  EXPECT_GT((world.X_WorldPersonHead().translation() - X_WorldHead.translation()).norm(), 0.01)
      << "the head moves";
}

}  // namespace
}  // namespace gazed::sim

namespace gazed::sim {
namespace {

// The default scene's person wears the catalogued photo (grace_hopper, from Debian's
// python-matplotlib-data): her dark cap, eyes and glasses give the head near-black
// pixels, which a skin-coloured head never has (its shading keeps it above 70 grey).
TEST_F(SimCamerasTest, ThePersonWearsAFacePhoto) {
  SceneSpec scene = LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json");
  ASSERT_TRUE(scene.person.face_photo.has_value());
  EXPECT_EQ(scene.person.face_photo->name, "grace_hopper");
  auto dark_fraction = [](const SceneSpec& s) {
    SimWorld world(s);
    world.SetHeadPosition(HeadJoint::kNeckTilt, 0.0);
    world.SetHeadPosition(HeadJoint::kHeadTilt, 0.1);
    world.Step(1500);
    SimCameras cameras(world, {});
    const EyeImage image = cameras.Render(Eye::kLeft);
    cv::Mat grey;
    cv::cvtColor(image.rgb, grey, cv::COLOR_RGB2GRAY);
    const cv::Mat head = image.truth_ids == kPersonHeadTruthId;
    return static_cast<double>(cv::countNonZero(head & (grey < 40))) / cv::countNonZero(head);
  };
  const double photo = dark_fraction(scene);
  scene.person.face_photo.reset();
  EXPECT_GT(photo, 0.03);
  EXPECT_EQ(dark_fraction(scene), 0.0);
}

// A face the catalogue does not know is a scene error that lists the known faces.
TEST(SceneFaceTest, UnknownFaceIsAClearError) {
  try {
    ParseScene(R"({"person": {"face": "nobody"}})", "test.json");
    FAIL() << "accepted an unknown face";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("person.face"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("grace_hopper"), std::string::npos) << e.what();
  }
}


TEST(SimCamerasOptionsTest, NameEachFieldOutOfRange) {
  SimCameras::Options options;
  EXPECT_TRUE(options.IsValid(nullptr));
  options.camera.fy = 0;
  options.light.direction_W.setZero();
  options.light.ambient = -0.5;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "camera: focal lengths fx = 277.1, fy = 0 must be finite and > 0; "
                   "light.direction_W (0, 0, 0) is not a finite, non-zero vector; light.ambient -0.5 is not >= 0");
  const SimWorld world(ParseScene("{}", "empty"));
  EXPECT_THROW(SimCameras(world, options), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::sim
