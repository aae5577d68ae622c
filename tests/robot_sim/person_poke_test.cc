// The simulated person's hand (thesis 6.4): it pokes objects on the table, from a scene
// file's script or on request, and the robot's eyes see the hand and the arm do it.
#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "robot_sim/person_hand.h"
#include "robot_sim/scene.h"
#include "robot_sim/sim_cameras.h"
#include "robot_sim/sim_world.h"

namespace gazed::sim {
namespace {

SceneSpec FourObjects() { return LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json"); }

Eigen::Vector3d Where(const SimWorld& world, const std::string& id) {
  for (const ObjectTruth& object : world.objects()) {
    if (object.id == id) return object.X_WorldObject.translation();
  }
  throw std::runtime_error("no object " + id);
}

void StepWhilePoking(SimWorld& world) {
  for (int i = 0; i < 100 && world.person_poking(); ++i) world.Step(100);
  world.Step(1000);  // the object comes to rest
}

TEST(PersonPokeTest, TheHandStrikesEachObjectTheWayItSweepsAndGoesBackToRest) {
  for (const std::string id : {"cube", "ball"}) {  // one that slides, one that rolls
    SimWorld world(FourObjects());
    world.Step(200);
    const Eigen::Vector3d rest = world.person_hand_position(), before = Where(world, id);
    world.PersonPoke(id, M_PI);  // towards the robot
    EXPECT_TRUE(world.person_poking());
    StepWhilePoking(world);
    EXPECT_FALSE(world.person_poking());
    const Eigen::Vector3d moved = Where(world, id) - before;
    EXPECT_LT(moved.x(), -0.01) << id << " moved " << moved.transpose();
    EXPECT_LT(std::abs(moved.y()), std::abs(moved.x()) + 0.02) << id << " moved " << moved.transpose();
    EXPECT_LT((world.person_hand_position() - rest).norm(), 0.02) << id;
  }
}

TEST(PersonPokeTest, ASceneFileScriptsPokesAtTheirTimes) {
  SceneSpec scene = ParseScene(R"({"person": {"pokes": [{"object": "it", "at_s": 0.5, "direction_deg": 90}]},
                                   "objects": [{"id": "it", "position": [0.55, 0.0]}]})",
                               "test scene");
  ASSERT_EQ(scene.person.pokes.size(), 1u);
  SimWorld world(scene);
  world.Step(400);
  EXPECT_FALSE(world.person_poking());
  world.Step(200);
  EXPECT_TRUE(world.person_poking());
  const Eigen::Vector3d before = Where(world, "it");
  StepWhilePoking(world);
  const Eigen::Vector3d moved = Where(world, "it") - before;
  EXPECT_GT(moved.y(), 0.01) << "swept to the robot's left: " << moved.transpose();
  world.Reset();  // the script starts again
  world.Step(600);
  EXPECT_TRUE(world.person_poking());
}

TEST(PersonPokeTest, BadPokesAreClearErrors) {
  const auto parse_error = [](const std::string& pokes) {
    try {
      ParseScene(R"({"person": {"pokes": )" + pokes + R"(}, "objects": [{"id": "it"}]})", "s.json");
    } catch (const SceneError& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(parse_error(R"([{"object": "nothing", "at_s": 1}])"),
            "s.json: person.pokes[0].object: 'nothing' is not an object of the scene");
  EXPECT_EQ(parse_error(R"([{"object": "it", "at_s": 2}, {"object": "it", "at_s": 1}])"),
            "s.json: person.pokes[1].at_s: pokes must be in time order, from 0");
  EXPECT_EQ(parse_error(R"({"object": "it"})"), "s.json: person.pokes: must be an array");

  SimWorld nobody(ParseScene(R"({"objects": [{"id": "it"}]})", "no person"));
  EXPECT_THROW(nobody.PersonPoke("it", 0), NotNow);
  SimWorld world(FourObjects());
  EXPECT_THROW(world.PersonPoke("nothing", 0), NoSuchObject);
  EXPECT_THROW(world.PersonPoke("cube", std::nan("")), std::invalid_argument);
  world.PersonPoke("cube", 0);
  EXPECT_THROW(world.PersonPoke("car", 0), NotNow) << "one poke at a time";
}

TEST(PersonPokeTest, TheArmBendsAtTheElbowAndLeansInBeyondItsReach) {
  const Eigen::Vector3d shoulder(1.3, 0.17, 1.1);
  const PersonArmPose near = PosePersonArm(shoulder, shoulder + Eigen::Vector3d(-0.3, 0, -0.3));
  EXPECT_NEAR((near.elbow - near.shoulder).norm(), PersonArmGeometry::kUpperArm, 1e-9);
  EXPECT_NEAR((near.hand - near.elbow).norm(), PersonArmGeometry::kForearm, 1e-9);
  EXPECT_TRUE(near.shoulder.isApprox(shoulder));
  EXPECT_LT(near.elbow.z(), (near.shoulder.z() + near.hand.z()) / 2) << "the elbow hangs down";
  const PersonArmPose far = PosePersonArm(shoulder, shoulder + Eigen::Vector3d(-1.2, 0, -0.3));
  EXPECT_LT(far.shoulder.x(), shoulder.x() - 0.3) << "leans in";
  EXPECT_NEAR((far.hand - far.shoulder).norm(), 0.99 * (PersonArmGeometry::kUpperArm + PersonArmGeometry::kForearm), 1e-9);
}

class PersonPokeCameraTest : public ::testing::Test {
 protected:
  void SetUp() override { setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0); }
};

TEST_F(PersonPokeCameraTest, TheRobotSeesTheHandOnlyWhileItPokes) {
  SimWorld world(FourObjects());
  SimCameras cameras(world, {});
  world.Step(200);
  const auto arm_pixels = [&] {
    const EyeImage image = cameras.Render(Eye::kLeft);
    return cv::countNonZero(image.truth_ids == kPersonArmTruthId);
  };
  EXPECT_EQ(arm_pixels(), 0) << "at rest the hand hangs below the table";
  world.PersonPoke("car", M_PI);
  int most = 0;
  while (world.person_poking()) {
    world.Step(150);
    most = std::max(most, arm_pixels());
  }
  EXPECT_GT(most, 300) << "the hand and forearm come into view as they strike";
  world.Step(500);
  EXPECT_EQ(arm_pixels(), 0);
}

}  // namespace
}  // namespace gazed::sim
