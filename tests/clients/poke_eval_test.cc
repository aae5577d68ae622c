// The poke evaluation end to end on the simulated robot: one recorded poke per action is
// segmented by the real pipeline and scored against the truth; and the shape classifier.
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "clients/poke_eval/poke_recording.h"
#include "clients/poke_eval/poke_scenes.h"
#include "clients/poke_eval/poke_scoring.h"
#include "clients/poke_eval/shape_classes.h"
#include "robot_sim/sim_world.h"

namespace gazed::poke_eval {
namespace {

class PokeEvalTest : public ::testing::TestWithParam<PokeAction> {
 protected:
  static void SetUpTestSuite() { setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0); }
};

// A cube alone on the plain table (dev seeds: 0, 4, 8 are the cube, one per action).
TEST_P(PokeEvalTest, APokedCubeIsFoundAtContactAndCutOutWithoutTheArm) {
  const auto seed = static_cast<uint32_t>(4 * static_cast<int>(GetParam()));
  const PokeScene scene = MakePokeScene(SceneType::kPlain, seed);
  ASSERT_EQ(scene.target, "cube");
  const RecordedPoke poke = RecordPoke(scene, GetParam(), Poker::kRobot, {}, seed);
  ASSERT_GT(poke.truth_contact, 10) << "the cube moved before the strike";
  // The cube is on the left, too far left for the right arm to sweep it leftwards.
  EXPECT_EQ(poke.arm_id, sim::kLeftArmTruthId);
  const PokeScore score = ScorePoke(poke, {});
  EXPECT_TRUE(score.contact_right) << "found " << score.found_contact << ", truth " << score.truth_contact;
  EXPECT_EQ(score.failure, "");
  EXPECT_GT(score.active_iou, 0.7);
  EXPECT_LT(score.arm_fraction, 0.05);
  EXPECT_GT(score.features.area_px, 500);
  EXPECT_FALSE(score.strip.empty());
}

INSTANTIATE_TEST_SUITE_P(EachAction, PokeEvalTest,
                         ::testing::Values(PokeAction::kPushAway, PokeAction::kSideTapLeft, PokeAction::kSideTapRight),
                         [](const ::testing::TestParamInfo<PokeAction>& param) {
                           std::string name = PokeActionName(param.param);
                           std::erase(name, '-');
                           return name;
                         });

// The yellow cube near the midline, tapped to the left (dev seed 5): the right arm does it,
// from the side the sweep starts on, not the left arm reaching across and hiding the cube.
TEST(PokeEvalSideTest, ASideTapComesFromTheArmOnTheSideItStartsFrom) {
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0);
  const PokeScene scene = MakePokeScene(SceneType::kYellow, 5);
  const RecordedPoke poke = RecordPoke(scene, PokeAction::kSideTapLeft, Poker::kRobot, {}, 5);
  EXPECT_EQ(poke.arm_id, sim::kRightArmTruthId);
  const PokeScore score = ScorePoke(poke, {});
  EXPECT_TRUE(score.contact_right) << "found " << score.found_contact << ", truth " << score.truth_contact;
  EXPECT_GT(score.active_iou, 0.6);
  EXPECT_LT(score.arm_fraction, 0.05);
}

// The car pushed away (dev seed 37): the flipper rising towards it grows in the image and
// a contact is called on the arm's own motion, 30 frames early; its cut is refused. The
// watch goes on and the real contact, a frame from the truth's, gives the car's mask.
TEST(PokeEvalSideTest, AnEarlyContactWhoseCutIsRefusedIsFollowedByTheRealOne) {
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0);
  const PokeScene scene = MakePokeScene(SceneType::kPlain, 37);
  ASSERT_EQ(scene.target, "car");
  const RecordedPoke poke = RecordPoke(scene, PokeAction::kPushAway, Poker::kRobot, {}, 37);
  ScoringOptions once;
  once.watch.max_contacts = 1;
  const PokeScore early = ScorePoke(poke, once);
  EXPECT_LT(early.found_contact, poke.truth_contact - 10);
  EXPECT_EQ(early.failure.rfind("refused", 0), 0u) << early.failure;
  ScoringOptions watch_on = once;
  watch_on.watch.max_contacts = segmentation::PokeWatchOptions{}.max_contacts;
  const PokeScore score = ScorePoke(poke, watch_on);
  EXPECT_TRUE(score.contact_right) << "found " << score.found_contact << ", truth " << score.truth_contact;
  EXPECT_EQ(score.failure, "");
  EXPECT_GT(score.active_iou, 0.7);
}

// The person's hand strikes the car (dev seed 1): the same watcher, knowing nothing of who
// pokes, finds the contact and cuts out both the car and the hand (thesis 6.4).
TEST(PersonPokeEvalTest, APersonsPokeIsFoundByVisionAloneAndTheHandIsSegmented) {
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0);
  const PokeScene scene = MakePokeScene(SceneType::kPlain, 1);
  ASSERT_EQ(scene.target, "car");
  const RecordedPoke poke = RecordPoke(scene, PokeAction::kPushAway, Poker::kPerson, {}, 1);
  ASSERT_GT(poke.truth_contact, 10) << "the car moved before the hand came";
  const PokeScore score = ScorePoke(poke, {});
  EXPECT_TRUE(score.contact_right) << "found " << score.found_contact << ", truth " << score.truth_contact;
  EXPECT_EQ(score.failure, "");
  EXPECT_GT(score.active_iou, 0.6);
  EXPECT_GT(score.manipulator_iou, 0.4) << "the hand and forearm, from the frames before contact";
  EXPECT_EQ(ParsePoker(PokerName(Poker::kPerson)), Poker::kPerson);
  EXPECT_THROW(ParsePoker("dog"), std::invalid_argument);
}

TEST(ShapeClassesTest, LeaveOneOutNearestNeighbourCountsEachSampleAgainstTheOthers) {
  const std::vector<ShapeSample> two_clusters = {{"cube", 1400, 0.0005}, {"cube", 1450, 0.0006},
                                                 {"bottle", 2400, 0.02}, {"bottle", 2350, 0.022}};
  EXPECT_DOUBLE_EQ(LeaveOneOutAccuracy(two_clusters), 1.0);
  const std::vector<ShapeSample> interleaved = {{"a", 100, 0.1}, {"b", 101, 0.1}, {"a", 300, 0.3}, {"b", 301, 0.3}};
  EXPECT_DOUBLE_EQ(LeaveOneOutAccuracy(interleaved), 0.0);
  EXPECT_DOUBLE_EQ(LeaveOneOutAccuracy({{"a", 1, 1}}), 0.0);
}

TEST(PokeScenesTest, SceneNamesRoundTripAndAnUnknownOneIsNamed) {
  for (SceneType t : {SceneType::kPlain, SceneType::kYellow, SceneType::kCamouflage, SceneType::kClutter, SceneType::kTen}) {
    EXPECT_EQ(ParseSceneType(SceneTypeName(t)), t);
  }
  try {
    ParseSceneType("carpet");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown scene type 'carpet' (plain, yellow, camouflage, clutter, ten)");
  }
  const PokeScene a = MakePokeScene(SceneType::kPlain, 5), b = MakePokeScene(SceneType::kPlain, 5);
  ASSERT_EQ(a.scene.objects.size(), 1u);
  EXPECT_EQ(a.scene.objects[0].position_xy, b.scene.objects[0].position_xy) << "deterministic in the seed";
  std::set<std::string> targets;
  for (uint32_t seed = 0; seed < 4; ++seed) targets.insert(MakePokeScene(SceneType::kPlain, seed).target);
  EXPECT_EQ(targets.size(), 4u) << "the four objects in turn";
  targets.clear();
  for (uint32_t seed = 0; seed < 11; ++seed) targets.insert(MakePokeScene(SceneType::kTen, seed).target);
  EXPECT_EQ(targets.size(), 11u) << "ten_objects.json's eleven in turn";
}

}  // namespace
}  // namespace gazed::poke_eval
