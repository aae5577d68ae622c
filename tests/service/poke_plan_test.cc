// The sweep a poke plans, against the arm's own model: it passes through the target in the
// action's direction, stays within the joints' ranges and ends where it began.
#include "service/behaviour/poke_plan.h"

#include <gtest/gtest.h>

namespace gazed {
namespace {

TEST(PokePlanTest, EachActionSweepsThroughTheTargetAndReturnsToRest) {
  const tracking::ArmGeometry geometry;
  const Eigen::Vector3d target(0.45, 0.15, 0.78);
  const tracking::ArmAngles rest{};
  const struct {
    PokeAction action;
    Eigen::Vector3d direction;  // for the left arm, the target being on the left
  } cases[] = {{PokeAction::kSideTap, {0, -1, 0}}, {PokeAction::kBackSlap, {0, 1, 0}},
               {PokeAction::kPullIn, {-1, 0, 0}}, {PokeAction::kPushAway, {1, 0, 0}}};
  for (const auto& c : cases) {
    const ArmPath path = PlanPoke(geometry, target, c.action, rest, rest);
    EXPECT_EQ(path.side, tracking::ArmSide::kLeft) << "the arm on the target's side";
    const Eigen::Vector3d sweep = path.sweep_to - path.sweep_from;
    EXPECT_GT(sweep.normalized().dot(c.direction), 0.99) << PokeActionName(c.action);
    // The tip passes within a centimetre of the target's strike point during the sweep.
    double nearest = 1;
    for (double t = path.sweep_start_s; t <= path.sweep_end_s; t += 0.01) {
      const Eigen::Vector3d tip = tracking::FlipperTip(geometry, path.side, path.At(t));
      nearest = std::min(nearest, (tip.head<2>() - target.head<2>()).norm());
    }
    EXPECT_LT(nearest, 0.01) << PokeActionName(c.action);
    for (const tracking::ArmAngles& q : path.q) {
      for (int j = 0; j < tracking::kArmJointCount; ++j) {
        EXPECT_GE(q[j], geometry.min_rad[j]);
        EXPECT_LE(q[j], geometry.max_rad[j]);
      }
    }
    EXPECT_EQ(path.At(path.duration_s() + 1), rest) << "back at rest, and held there";
    EXPECT_EQ(path.At(0), rest);
  }
}

// At the edge of the arm's reach: the flipper may come down a little short before the
// target, but the sweep still passes through it.
TEST(PokePlanTest, AtTheEdgeOfReachTheSweepStillPassesThroughTheTarget) {
  const tracking::ArmGeometry geometry;
  for (const auto& [action, target] : {std::pair{PokeAction::kSideTap, Eigen::Vector3d(0.61, 0.0, 0.79)},
                                       std::pair{PokeAction::kBackSlap, Eigen::Vector3d(0.61, 0.1, 0.79)}}) {
    const ArmPath path = PlanPoke(geometry, target, action, {}, {});
    double nearest = 1;
    for (double t = path.sweep_start_s; t <= path.sweep_end_s; t += 0.01) {
      nearest = std::min(nearest, (tracking::FlipperTip(geometry, path.side, path.At(t)).head<2>() - target.head<2>()).norm());
    }
    EXPECT_LT(nearest, 0.015) << PokeActionName(action);
  }
}

// Just beyond reach (a bottle lying away from the robot, fixated near its far end), the
// sweep runs a little nearer the shoulder, through the object's near part.
TEST(PokePlanTest, ATargetJustBeyondReachIsStruckAFewCentimetresNearerTheShoulder) {
  const tracking::ArmGeometry geometry;
  const Eigen::Vector3d target(0.66, 0.12, 0.76);
  const ArmPath path = PlanPoke(geometry, target, PokeAction::kSideTap, {}, {});
  EXPECT_GT(path.short_of_target_m, 0) << "the target itself is out of reach";
  EXPECT_LE(path.short_of_target_m, 0.02);
  double nearest = 1;
  for (double t = path.sweep_start_s; t <= path.sweep_end_s; t += 0.01) {
    nearest = std::min(nearest, (tracking::FlipperTip(geometry, path.side, path.At(t)).head<2>() - target.head<2>()).norm());
  }
  EXPECT_LT(nearest, 0.035) << "it passes through the object's near part";
  EXPECT_EQ(PlanPoke(geometry, Eigen::Vector3d(0.45, 0.15, 0.78), PokeAction::kSideTap, {}, {}).short_of_target_m, 0)
      << "a target within reach is struck where it is";
}

TEST(PokePlanTest, ATargetOutOfReachIsRefusedBeforeAnythingMoves) {
  try {
    PlanPoke(tracking::ArmGeometry{}, Eigen::Vector3d(0.95, -0.2, 0.78), PokeAction::kPushAway, {}, {});
    FAIL() << "a target 1 m away was planned";
  } catch (const PokeUnreachable& error) {
    EXPECT_NE(std::string(error.what()).find("the right arm cannot reach"), std::string::npos) << error.what();
  }
}

// Beside the target the flipper hangs as far as the reach allows: the wrist passes well
// above the strike, not flat along the table through what stands near the target (it
// was 3 cm below the tip before).
TEST(PokePlanTest, TheForearmStaysAboveTheTableAboutTheTarget) {
  const tracking::ArmGeometry geometry;
  for (const Eigen::Vector3d& target : {Eigen::Vector3d(0.58, 0.14, 0.80), Eigen::Vector3d(0.45, -0.15, 0.78)}) {
    for (PokeAction action : {PokeAction::kSideTap, PokeAction::kPushAway}) {
      const ArmPath path = PlanPoke(geometry, target, action, {}, {});
      double lowest_wrist_m = 10;
      for (double t = path.sweep_start_s; t <= path.sweep_end_s; t += 0.01) {
        const auto arm = tracking::ArmPolyline(geometry, path.side, path.At(t));
        lowest_wrist_m = std::min(lowest_wrist_m, arm[2].z() - arm[3].z());
      }
      EXPECT_GT(lowest_wrist_m, 0.05) << PokeActionName(action) << " at " << target.transpose();
    }
  }
}

// Stopped anywhere, the arm goes back to rest, and never far out to the side on the way.
TEST(PokePlanTest, ARetractFromAnywhereAlongThePathEndsAtRest) {
  const tracking::ArmGeometry geometry;
  const tracking::ArmAngles rest{};
  const ArmPath path = PlanPoke(geometry, Eigen::Vector3d(0.55, 0.12, 0.80), PokeAction::kSideTap, rest, rest);
  for (double along_s : {0.3, path.approach_end_s + 0.2, path.sweep_start_s + 0.4, path.sweep_end_s + 0.2}) {
    const ArmPath back = PlanRetract(geometry, path, along_s, path.At(along_s));
    EXPECT_EQ(back.At(back.duration_s()), rest) << "stopped " << along_s << " s along";
    for (const tracking::ArmAngles& q : back.q) {
      const Eigen::Vector3d tip = tracking::FlipperTip(geometry, path.side, q);
      EXPECT_LT(tip.y(), 0.35) << "stopped " << along_s << " s along: the tip strays out to the side";
    }
  }
}

TEST(PokePlanTest, PathsInterpolateBetweenWaypoints) {
  ArmPath path;
  path.time_s = {0, 1};
  path.q = {tracking::ArmAngles{}, tracking::ArmAngles{1, 2, 3, 4, 5, 6}};
  EXPECT_DOUBLE_EQ(path.At(0.25)[1], 0.5);
  EXPECT_DOUBLE_EQ(path.At(-1)[5], 0);
  EXPECT_DOUBLE_EQ(path.At(2)[5], 6);
}

TEST(PokeRecordTest, IdsAndNamesRoundTrip) {
  EXPECT_EQ(ParsePokeId("pokes/12"), 12u);
  for (const char* bad : {"pokes/", "pokes/0", "pokes/1x", "poke/1", "", "pokes/-3"}) {
    EXPECT_FALSE(ParsePokeId(bad).has_value()) << bad;
  }
  for (PokeAction a : {PokeAction::kSideTap, PokeAction::kBackSlap, PokeAction::kPullIn, PokeAction::kPushAway}) {
    EXPECT_EQ(ParsePokeAction(PokeActionName(a)), a);
  }
  EXPECT_EQ(ParsePokeStage("cancelled"), PokeStage::kCancelled);
  EXPECT_FALSE(ParsePokeStage("resting").has_value());
}

}  // namespace
}  // namespace gazed
