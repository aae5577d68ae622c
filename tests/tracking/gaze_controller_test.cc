// The gaze controller without the simulator: minimum-jerk profiles, option checks, VOR
// sign and gain on a synthetic gyro.
#include "common/units.h"
#include "tracking/gaze_controller.h"

#include <algorithm>
#include <limits>

#include <gtest/gtest.h>

#include "tracking/gaze_loop.h"
#include "tracking/minimum_jerk.h"

namespace gazed::tracking {
namespace {

TEST(MinimumJerkTest, StartsAndEndsAtRestAndPeaksAtTheMiddle) {
  EXPECT_EQ(MinimumJerk(0, 0.25), 0);
  EXPECT_EQ(MinimumJerk(0.25, 0.25), 1);
  EXPECT_EQ(MinimumJerk(0.5, 0.25), 1);
  EXPECT_NEAR(MinimumJerk(0.125, 0.25), 0.5, 1e-12);
  EXPECT_EQ(MinimumJerkRate(0, 0.25), 0);
  EXPECT_NEAR(MinimumJerkRate(0.125, 0.25), 1.875 / 0.25, 1e-12);
  const double h = 1e-6;
  EXPECT_NEAR((MinimumJerk(0.1 + h, 0.25) - MinimumJerk(0.1 - h, 0.25)) / (2 * h), MinimumJerkRate(0.1, 0.25), 1e-6);
}

TEST(GazeControllerTest, RefusesBadSettingsNamingThem) {
  GazeController controller({}, {});
  try {
    controller.SetTrajectoryTimes(0.5, 0.2);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& error) {
    EXPECT_EQ(std::string(error.what()),
              "trajectory times: neck_trajectory_s 0.2 is not >= eye_trajectory_s 0.5");
  }
  EXPECT_THROW(controller.SetVorGain(-1), std::invalid_argument);
  controller.SetVorGain(0.8);
  controller.SetTrajectoryTimes(0.2, 1.0);
  EXPECT_EQ(controller.options().vor_gain, 0.8);
  EXPECT_EQ(controller.options().neck_trajectory_s, 1.0);
}

TEST(GazeControllerTest, TheVorCounterRotatesTheEyesByItsGain) {
  GazeController::Options options;
  options.vor_gain = 0.9;
  options.drive_neck = false;
  HeadState state;
  GazeController controller(options, state);
  HeadCommand command;
  state.gyro_rad_s = Eigen::Vector3d(0, 0.2, 0.5);  // head turning left and down
  for (int i = 1; i <= 100; ++i) {
    state.time_s = 0.001 * i;
    command = controller.Update(state);
  }
  // The pan axes tilt with the eyes (by ~1 degree here), so pan sees cos(tilt) of the turn.
  EXPECT_NEAR(At(command.position, Joint::kLeftEyePan), -0.9 * 0.5 * 0.1, 1e-5);
  EXPECT_NEAR(At(command.position, Joint::kRightEyePan), -0.9 * 0.5 * 0.1, 1e-5);
  EXPECT_NEAR(At(command.position, Joint::kEyeTilt), -0.9 * 0.2 * 0.1, 1e-9);
  EXPECT_NEAR(At(command.velocity, Joint::kLeftEyePan), -0.45, 1e-3);
}

// The joints follow the commands exactly; the gyro reads the head link's rotation.
void Follow(const GazeController::Options& options, const HeadCommand& command, double dt, HeadState* state) {
  const Eigen::Matrix3d before = X_TorsoHead(options.geometry, state->q).linear();
  state->q = command.position;
  const Eigen::AngleAxisd turn(before.transpose() * X_TorsoHead(options.geometry, state->q).linear());
  state->gyro_rad_s = turn.axis() * turn.angle() / dt;
}

TEST(GazeControllerTest, ASaccadeFollowsMinimumJerkProfiles) {
  GazeController::Options options;
  HeadState state;
  GazeController controller(options, state);
  const Eigen::Vector3d target(0.8, 0.3, 1.0);
  controller.Saccade(state, target);
  EXPECT_EQ(controller.mode(), GazeMode::kSaccade);
  HeadCommand command;
  for (int i = 1; i <= 125; ++i) {  // half the eye trajectory; joints track commands exactly
    state.time_s = 0.001 * i;
    command = controller.Update(state);
    Follow(options, command, 0.001, &state);
  }
  const double half_pan = At(command.position, Joint::kLeftEyePan);
  const EyeAngles final_eyes = FixateEyes(options.geometry, state.q, target);
  EXPECT_GT(half_pan, 0.3 * final_eyes.left_pan);
  EXPECT_LT(half_pan, 0.7 * final_eyes.left_pan);
  for (int i = 126; i <= 400; ++i) {
    state.time_s = 0.001 * i;
    Follow(options, controller.Update(state), 0.001, &state);
  }
  EXPECT_EQ(controller.mode(), GazeMode::kFixate) << "the eyes have landed";
  EXPECT_TRUE(controller.eyes_done());
  EXPECT_FALSE(controller.neck_done()) << "the neck is still on its way";
  for (int i = 401; i <= 1500; ++i) {
    state.time_s = 0.001 * i;
    Follow(options, controller.Update(state), 0.001, &state);
  }
  EXPECT_TRUE(controller.neck_done());
  // The neck carries the gaze at the end, the eyes counter-rotated by the VOR. Without
  // vision to correct it, the parallax of the eyes' ~0.1 m lever arm remains (~3 deg).
  const EyeAngles eyes = FixateEyes(options.geometry, state.q, target);
  EXPECT_NEAR(At(state.q, Joint::kLeftEyePan), eyes.left_pan, 0.07);
  EXPECT_LT(std::abs(At(state.q, Joint::kLeftEyePan)), 0.1) << "eyes nearly centred";
  EXPECT_GT(At(state.q, Joint::kNeckPan), 0.3);
}

TEST(GazeControllerTest, ReachIsNeckAndEyesTogether) {
  const GazeController controller({}, {});
  const JointAngles rest{};
  const Eigen::Isometry3d X_TorsoLeftEye = X_TorsoEye(HeadGeometry(), rest, Side::kLeft);
  const Eigen::Vector3d eye = X_TorsoLeftEye.translation();
  auto far = [&](double azimuth_deg) {
    GazeDirection direction;
    direction.azimuth_rad = Rad(azimuth_deg);
    return Eigen::Vector3d(eye + 20.0 * UnitVector(direction));
  };
  EXPECT_TRUE(controller.Reachable(rest, far(0)));
  EXPECT_TRUE(controller.Reachable(rest, far(120)));
  EXPECT_FALSE(controller.Reachable(rest, far(130))) << "85 deg of neck pan and 40 of the eyes";
  EXPECT_FALSE(controller.Reachable(rest, Eigen::Vector3d(eye - Eigen::Vector3d(1, 0, 0)))) << "behind the head";
}

TEST(GazeControllerTest, ReachDoesNotDependOnWhereTheHeadIsTurnedNow) {
  const GazeController controller({}, {});
  JointAngles turned{};  // as gazed's head is after a look at (45, -20) deg
  At(turned, Joint::kNeckPan) = Rad(44.92);
  At(turned, Joint::kNeckTilt) = -Rad(5.61);
  At(turned, Joint::kHeadTilt) = Rad(25.78);
  const Eigen::Vector3d eye = X_TorsoEye(HeadGeometry(), turned, Side::kLeft).translation();
  for (const double azimuth_deg : {-60.0, -100.0, 120.0}) {
    GazeDirection direction;
    direction.azimuth_rad = Rad(azimuth_deg);
    EXPECT_TRUE(controller.Reachable(turned, eye + 20.0 * UnitVector(direction))) << azimuth_deg << " deg";
  }
}

TEST(GazeControllerTest, AFixationThatWantsTheEyesPastTheirLimitsIsGivenUp) {
  GazeController::Options options;
  HeadState state;
  GazeController controller(options, state);
  controller.Saccade(state, Eigen::Vector3d(-1.5, 0.5, 1.3));  // behind and to the left: past reach
  HeadCommand command;
  for (int i = 1; i <= 4000 && controller.failure() == GazeFailure::kNone; ++i) {
    state.time_s = 0.001 * i;
    command = controller.Update(state);
    Follow(options, command, 0.001, &state);
  }
  EXPECT_NE(controller.failure(), GazeFailure::kNone) << "it never gave up";
  EXPECT_LT(state.time_s, 2.5);
  EXPECT_LE(std::abs(At(command.position, Joint::kNeckPan)), options.neck_pan_limit_rad + 1e-9);
  controller.Hold(state);
  EXPECT_EQ(controller.failure(), GazeFailure::kNone) << "cleared by the next request";
}

TEST(GazeControllerTest, TheNeckKeepsOffItsLimitsWhileTheEyesCanMakeUpTheRest) {
  GazeController::Options options;
  HeadState state;
  GazeController controller(options, state);
  controller.Saccade(state, Eigen::Vector3d(0.5, 0, 0.76));  // on the table: ~58 deg down
  for (int i = 1; i <= 3000; ++i) {
    state.time_s = 0.001 * i;
    Follow(options, controller.Update(state), 0.001, &state);
  }
  EXPECT_LE(At(state.q, Joint::kNeckTilt), options.neck_tilt_limit_rad - options.comfort_margin_rad + 1e-3);
  EXPECT_EQ(controller.failure(), GazeFailure::kNone);
}


// Joints too slow for their trajectories (a large turn at a joint's top speed, a loaded
// machine's late ticks): the saccade is given up late, fixation goes on from there, and
// the motion is done once the joints get there after all, not never.
TEST(GazeControllerTest, ASaccadeWhoseJointsLagIsDoneWhenTheyArriveAfterAll) {
  GazeController::Options options;
  HeadState state;
  GazeController controller(options, state);
  const Eigen::Vector3d target(0.8, 0.6, 1.0);
  controller.Saccade(state, target);
  const double late_s = options.neck_trajectory_s + options.saccade_late_s;
  double missed_at = -1, done_at = -1;
  for (int i = 1; i <= 8000 && done_at < 0; ++i) {
    state.time_s = 0.001 * i;
    HeadCommand command = controller.Update(state);
    for (Joint j : {Joint::kNeckPan, Joint::kNeckTilt, Joint::kEyeTilt, Joint::kLeftEyePan, Joint::kRightEyePan}) {
      const double rate = j == Joint::kNeckPan || j == Joint::kNeckTilt ? 0.3 : 0.1;  // rad/s
      At(command.position, j) = At(state.q, j) + std::clamp(At(command.position, j) - At(state.q, j), -rate * 1e-3, rate * 1e-3);
    }
    Follow(options, command, 0.001, &state);
    if (missed_at < 0 && controller.failure() == GazeFailure::kSaccadeMissed) missed_at = state.time_s;
    if (controller.eyes_done() && controller.neck_done()) done_at = state.time_s;
  }
  EXPECT_NEAR(missed_at, late_s, 0.002) << "given up when late";
  EXPECT_EQ(controller.mode(), GazeMode::kFixate) << "fixation goes on from where the eyes got to";
  EXPECT_GT(done_at, late_s) << "done at the landing, after the miss";
  // On the target but for the eyes' parallax, which vision would correct (as above).
  const EyeAngles eyes = FixateEyes(options.geometry, state.q, target);
  EXPECT_NEAR(At(state.q, Joint::kLeftEyePan), eyes.left_pan, 0.07);
  EXPECT_NEAR(At(state.q, Joint::kEyeTilt), eyes.tilt, 0.07);
}

TEST(GazeControllerTest, OptionsNameEachFieldOutOfRange) {
  GazeController::Options options;
  std::string error = "untouched";
  EXPECT_TRUE(options.IsValid(&error));
  EXPECT_EQ(error, "untouched");
  options.geometry.neck_pan_at.x() = std::numeric_limits<double>::quiet_NaN();
  options.camera.fx = 0;
  options.eye_trajectory_s = -1;
  options.vor_gain = 2;
  options.comfort_margin_rad = 1;  // past eye_limit_rad
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error,
            "geometry.neck_pan_at (nan, 0, 1.2) is not finite; camera.fx 0 is not > 0; eye_trajectory_s -1 is not > 0; "
            "vor_gain 2 is not in [0, 1.5]; comfort_margin_rad 1 is not in [0, eye_limit_rad 0.698132)");
  EXPECT_FALSE(options.IsValid(nullptr));
  EXPECT_THROW(GazeController(options, {}), std::invalid_argument);
}

TEST(GazeLoopTest, OptionsNameNestedFieldsAfterTheirPart) {
  GazeLoop::Options options;
  EXPECT_TRUE(options.IsValid(nullptr));
  options.controller.okr_gain = -0.5;
  options.attention.habituation.build_time_s = 0;
  options.tracker.template_px = 20;
  options.present_similarity = 1.5;
  options.social_direction.elevation_rad = 2;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error,
            "controller.okr_gain -0.5 is not in [0, 1]; attention.habituation.build_time_s 0 is not > 0; "
            "tracker.template_px 20 is not odd and >= 3; present_similarity 1.5 is not in [0, 1]; "
            "social_direction.elevation_rad 2 is not in [-pi/2, pi/2]");
  GazeLink link;
  EXPECT_THROW(GazeLoop(options, {}, nullptr, &link), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::tracking
