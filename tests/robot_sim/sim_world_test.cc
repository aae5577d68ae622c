#include "robot_sim/sim_world.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "robot_sim/scene.h"
#include "robot_sim/scripted_poke.h"

namespace gazed::sim {
namespace {

SceneSpec FourObjects() { return LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json"); }

const ObjectTruth& Find(const std::vector<ObjectTruth>& objects, const std::string& id) {
  for (const auto& object : objects) {
    if (object.id == id) return object;
  }
  throw std::runtime_error("no object " + id);
}

TEST(SimWorldTest, ObjectsRestOnTheTable) {
  SimWorld world(FourObjects());
  world.Step(500);
  EXPECT_NEAR(world.time_s(), 0.5, 1e-9);
  const auto objects = world.objects();
  for (const ObjectSpec& spec : world.scene().objects) {
    const ObjectTruth& object = Find(objects, spec.id);
    EXPECT_NEAR(object.X_WorldObject.translation().x(), spec.position_xy.x(), 0.005) << object.id;
    EXPECT_NEAR(object.X_WorldObject.translation().y(), spec.position_xy.y(), 0.005) << object.id;
    EXPECT_LT(object.velocity_W.norm(), 0.01) << object.id;
    EXPECT_GT(object.X_WorldObject.translation().z(), world.scene().table.height_m) << object.id;
  }
}

TEST(SimWorldTest, APushedBallRollsOffWhereItWasAndABadPushIsRefused) {
  SimWorld world(FourObjects());
  world.Step(300);
  const std::string id = "ball";
  const Eigen::Vector3d before = Find(world.objects(), id).X_WorldObject.translation();
  world.Push(id, {0, 0.4, 0});
  EXPECT_NEAR(Find(world.objects(), id).velocity_W.y(), 0.4, 1e-6);
  world.Step(300);
  const Eigen::Vector3d after = Find(world.objects(), id).X_WorldObject.translation();
  EXPECT_GT(after.y() - before.y(), 0.03) << "it rolled the way it was struck";
  EXPECT_LT(std::abs(after.x() - before.x()), after.y() - before.y());
  EXPECT_THROW(world.Push("no-such-object", {0, 0.4, 0}), NoSuchObject);
  EXPECT_THROW(world.Push(id, {std::nan(""), 0, 0}), std::invalid_argument);
}

// Set down inside another object, the contact would stiffen the physics until a step never
// ends: such a place is refused, and a free one beside it (the bottle lies along x) is not.
// Objects taken away are kept apart there too.
TEST(SimWorldTest, AnObjectIsNotSetDownWhereAnotherStands) {
  SimWorld world(FourObjects());
  world.Step(300);
  const Eigen::Vector3d car = Find(world.objects(), "car").X_WorldObject.translation();
  try {
    world.Place("cube", Eigen::Vector2d(car.x() + 0.02, car.y()));
    ADD_FAILURE() << "the cube was set down inside the car";
  } catch (const NotNow& error) {
    EXPECT_NE(std::string(error.what()).find("'cube' would stand in 'car'"), std::string::npos) << error.what();
  }
  world.Place("cube", Eigen::Vector2d(0.60, 0.18));  // beside the bottle lying at (0.60, 0.10), 0.015 m to spare
  world.Place("car", std::nullopt);
  world.Place("bottle", std::nullopt);
  world.Place("ball", Eigen::Vector2d(car.x(), car.y()));  // where the car stood before it was taken away
  world.Step(300);
  EXPECT_NEAR(world.time_s(), 0.6, 1e-9);
  EXPECT_NEAR(Find(world.objects(), "cube").X_WorldObject.translation().y(), 0.18, 0.005);
  EXPECT_NEAR(Find(world.objects(), "ball").X_WorldObject.translation().x(), car.x(), 0.01);
}

}  // namespace
}  // namespace gazed::sim

namespace gazed::sim {
namespace {

SceneSpec OneObject(const std::string& kind, double yaw_deg) {
  return ParseScene(R"({"objects": [{"id": "it", "kind": ")" + kind +
                        R"(", "position": [0.45, 0.15], "yaw_deg": )" + std::to_string(yaw_deg) + "}]}",
                    "test scene");
}

// A side-tap at 30 degrees to the object's long axis, so how it moves says how it rolls:
// the car must turn the push into rolling along its axis, the bottle across its own.
PokeOutcome PokeAtAnAngle(const std::string& kind) {
  SimWorld world(OneObject(kind, 0));
  world.Step(200);
  return ScriptedPoke(world, Arm::kLeft, "it", -M_PI / 6);
}

TEST(SimWorldPokeTest, CubeStruckByTheArmMoves) {
  const PokeOutcome poke = PokeAtAnAngle("cube");
  EXPECT_GT(poke.displacement_W.norm(), 0.01) << poke.displacement_W.transpose();
}

TEST(SimWorldPokeTest, CarRollsAlongItsAxis) {
  const PokeOutcome poke = PokeAtAnAngle("car");
  EXPECT_GT(poke.path_along_m, 2 * poke.path_across_m) << poke.path_along_m << " " << poke.path_across_m;
  EXPECT_GT(poke.path_along_m, 0.02);
}

TEST(SimWorldPokeTest, BottleRollsAcrossItsAxis) {
  const PokeOutcome poke = PokeAtAnAngle("bottle");
  EXPECT_GT(poke.path_across_m, 2 * poke.path_along_m) << poke.path_along_m << " " << poke.path_across_m;
  EXPECT_GT(poke.path_across_m, 0.02);
}

TEST(SimWorldPokeTest, BallRollsBothWays) {
  const PokeOutcome poke = PokeAtAnAngle("ball");
  EXPECT_GT(poke.path_along_m, 0.02) << poke.path_along_m << " " << poke.path_across_m;
  EXPECT_GT(poke.path_across_m, 0.02) << poke.path_along_m << " " << poke.path_across_m;
}

}  // namespace
}  // namespace gazed::sim

namespace gazed::sim {
namespace {

TEST(SimWorldTest, SameSceneAndCommandsGiveTheSameWorld) {
  auto run = [] {
    SimWorld world(OneObject("cube", 20));
    world.SetHeadPosition(HeadJoint::kNeckPan, 0.2);
    ScriptedPoke(world, Arm::kLeft, "it", -M_PI / 3);
    return world.objects();
  };
  const auto first = run(), second = run();
  ASSERT_EQ(first.size(), second.size());
  for (size_t i = 0; i < first.size(); ++i) {
    EXPECT_TRUE(first[i].X_WorldObject.isApprox(second[i].X_WorldObject, 0)) << first[i].id;
  }
}


TEST(SimWorldTest, OptionsNameEachFieldOutOfRange) {
  SimOptions options;
  EXPECT_TRUE(options.IsValid(nullptr));
  options.physics_step_s = 0;
  options.accuracy = 1;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "physics_step_s 0 is not > 0; accuracy 1 is not in (0, 1)");
  EXPECT_THROW(SimWorld(ParseScene("{}", "empty"), options), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::sim
