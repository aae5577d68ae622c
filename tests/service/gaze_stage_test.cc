// The gaze and head-pose stages in-process, on a FakeRobot whose control ticks the test
// runs: how frames of the two eyes are paired, and every error a look can end in.
#include "service/stages/gaze_stage.h"

#include <cmath>
#include <future>
#include <limits>

#include <gtest/gtest.h>

#include "common/units.h"
#include "robot_sim/render/camera_model.h"
#include "service/behaviour/look_behaviour.h"
#include "service/camera/camera_options.h"
#include "service/stages/camera_pinhole.h"
#include "service/stages/head_pose_stage.h"
#include "tests/support/expect_throws.h"
#include "tests/support/fake_robot.h"

namespace gazed {
namespace {

using namespace std::chrono_literals;
using Code = GazeRequestError::Code;

DdsOptions LoopbackDds() {
  DdsOptions options;
  options.domain = 201;
  options.shared_memory = false;
  options.name = "gaze_stage_test";
  return options;
}

/// A textured image: a seeded random pattern, so the tracker has something to hold.
Frame Image(int64_t stamp_ns, uint64_t sequence) {
  cv::Mat rgb(240, 320, CV_8UC3);
  cv::RNG rng(static_cast<uint64_t>(stamp_ns) + 7);
  rng.fill(rgb, cv::RNG::UNIFORM, 0, 255);
  return Frame{rgb, stamp_ns, sequence, std::nullopt};
}

class GazeStageTest : public ::testing::Test {
 protected:
  GazeStageTest()
      : dds_(LoopbackDds()),
        stage_(robot_, dds_, {PinholeOf(CameraOptions{}, cv::Size(320, 240)), ":memory:", false, {}, {}}),
        look_(stage_, arbiter_) {}

  /// A pair of the eyes with this stamp, as the frame loops hand it over.
  void Pair(int64_t stamp_ns) {
    stage_.OnEyeFrame(sim::Eye::kLeft, Image(stamp_ns, sequence_));
    stage_.OnEyeFrame(sim::Eye::kRight, Image(stamp_ns + 1, sequence_++));
    stage_.OnEyeFrame(sim::Eye::kRight, Image(stamp_ns, sequence_++));
  }
  /// The latest view once the worker has processed a pair with this stamp.
  std::optional<GazeView> ViewOf(int64_t stamp_ns) {
    for (int i = 0; i < 5000; ++i) {
      const std::optional<GazeView> view = stage_.LatestView();
      if (view && view->stamp_ns == stamp_ns) return view;
      std::this_thread::sleep_for(1ms);
    }
    return stage_.LatestView();
  }
  /// Starts a look and runs control ticks until it ends (at most 30 s of robot time).
  LookBehaviour::Result Look(const LookTarget& target, std::chrono::milliseconds deadline = 60s) {
    auto result = std::make_shared<std::promise<LookBehaviour::Result>>();
    std::future<LookBehaviour::Result> ended = result->get_future();
    look_.Look(target, std::chrono::steady_clock::now() + deadline,
               [result](const LookBehaviour::Result& r) { result->set_value(r); });
    for (int ticks = 0; ticks < 30000 && ended.wait_for(0ms) != std::future_status::ready; ticks += 10) {
      robot_.Tick(10);
      std::this_thread::sleep_for(100us);  // the worker and the calls' thread take their turn
    }
    EXPECT_EQ(ended.wait_for(10s), std::future_status::ready) << "the look never ended";
    return ended.get();
  }
  static std::string ErrorOf(const LookBehaviour::Result& result, Code* code) {
    const auto* error = std::get_if<GazeRequestError>(&result);
    if (error == nullptr) return "(no error)";
    *code = error->code();
    return error->what();
  }

  testing::FakeRobot robot_;
  DdsParticipant dds_;
  GazeStage stage_;
  Arbiter arbiter_;
  LookBehaviour look_;
  uint64_t sequence_ = 0;
};

TEST_F(GazeStageTest, PairsTheFramesOfBothEyesByTheirStamp) {
  stage_.OnEyeFrame(sim::Eye::kLeft, Image(1'000'000, 0));
  stage_.OnEyeFrame(sim::Eye::kRight, Image(2'000'000, 0));
  std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(stage_.LatestView().has_value()) << "frames of different instants are no pair";
  stage_.OnEyeFrame(sim::Eye::kRight, Image(1'000'000, 1));
  const std::optional<GazeView> view = ViewOf(1'000'000);
  ASSERT_TRUE(view.has_value());
  EXPECT_EQ(view->stamp_ns, 1'000'000);
  EXPECT_EQ(view->sequence, 0u);
  EXPECT_EQ(cv::norm(view->left_rgb, Image(1'000'000, 0).rgb, cv::NORM_L1), 0) << "left is left";
}

TEST_F(GazeStageTest, MalformedAndUnreachableTargetsAreRefusedBeforeAnythingMoves) {
  EXPECT_THROWS_MESSAGE(look_.Look(Eigen::Vector2d(400, 10), {}, [](auto&) {}), GazeRequestError,
                        "pixel (400, 10) is not in the 320x240 image");
  EXPECT_THROWS_MESSAGE(look_.Look(tracking::GazeDirection{std::nan(""), 0}, {}, [](auto&) {}), GazeRequestError,
                        "azimuth and elevation must be finite numbers of degrees");
  EXPECT_THROWS_MESSAGE(look_.Look(tracking::GazeDirection{Rad(200), 0}, {}, [](auto&) {}), GazeRequestError,
                        "direction (azimuth 200.0, elevation 0.0 deg) is out of the head's reach: azimuth within "
                        "about +-125.0, elevation from about -75.0 to 75.0 deg (neck and eyes together)");
  EXPECT_EQ(arbiter_.Holder(Resource::kHead), "") << "a refused look takes nothing";
}

TEST_F(GazeStageTest, LooksThatCannotStartSayWhy) {
  Code code = Code::kInvalid;
  EXPECT_EQ(ErrorOf(Look(Eigen::Vector2d(10, 10)), &code), "no frame seen yet (since the start or the last sim reset): a pixel has nothing to refer to");
  EXPECT_EQ(code, Code::kNotReady);
  EXPECT_EQ(ErrorOf(Look(PersonTarget{}), &code), "no frame seen yet (since the start or the last sim reset): nothing to look for a face in");
  EXPECT_EQ(code, Code::kNotReady);
  EXPECT_EQ(ErrorOf(Look(std::string("target-3")), &code),
            "no egomap entry 'target-3' (the egomap is empty: nothing has been fixated yet)");
  EXPECT_EQ(code, Code::kUnknownTarget);
  EXPECT_EQ(arbiter_.Holder(Resource::kHead), "") << "a look that ended gave the head back";
}

TEST_F(GazeStageTest, ALookAtADirectionEndsWithTheGazeThere) {
  const LookBehaviour::Result result = Look(tracking::GazeDirection{Rad(30), Rad(-10)});
  const auto* snapshot = std::get_if<GazeSnapshot>(&result);
  ASSERT_NE(snapshot, nullptr) << std::get<GazeRequestError>(result).what();
  EXPECT_TRUE(snapshot->eyes_done);
  EXPECT_NEAR(Deg(snapshot->gaze.azimuth_rad), 30, 1.0);
  EXPECT_NEAR(Deg(snapshot->gaze.elevation_rad), -10, 1.0);
}

TEST_F(GazeStageTest, ALookEndsAtItsDeadlineWhenTheRobotDoesNotMove) {
  auto result = std::make_shared<std::promise<LookBehaviour::Result>>();
  auto ended = result->get_future();
  look_.Look(tracking::GazeDirection{Rad(20), 0}, std::chrono::steady_clock::now() + 100ms,
             [result](const LookBehaviour::Result& r) { result->set_value(r); });
  ASSERT_EQ(ended.wait_for(10s), std::future_status::ready);  // no tick ever runs
  Code code = Code::kInvalid;
  EXPECT_EQ(ErrorOf(ended.get(), &code),
            "fixation not reached before the deadline (is the simulation paused? gazectl sim resume)");
  EXPECT_EQ(code, Code::kDeadline);
}

TEST_F(GazeStageTest, ANewerLookSupersedesOneOnItsWayAndStopEndsTheRest) {
  auto first = std::make_shared<std::promise<LookBehaviour::Result>>();
  auto second = std::make_shared<std::promise<LookBehaviour::Result>>();
  auto first_ended = first->get_future(), second_ended = second->get_future();
  const auto far = std::chrono::steady_clock::now() + 60s;
  look_.Look(tracking::GazeDirection{Rad(20), 0}, far, [first](const LookBehaviour::Result& r) { first->set_value(r); });
  look_.Look(tracking::GazeDirection{Rad(-20), 0}, far, [second](const LookBehaviour::Result& r) { second->set_value(r); });
  ASSERT_EQ(first_ended.wait_for(10s), std::future_status::ready);
  Code code = Code::kInvalid;
  EXPECT_EQ(ErrorOf(first_ended.get(), &code), "superseded by a newer request for the head");
  EXPECT_EQ(code, Code::kSuperseded);
  look_.Stop();
  ASSERT_EQ(second_ended.wait_for(10s), std::future_status::ready);
  EXPECT_EQ(ErrorOf(second_ended.get(), &code), "gazed is shutting down");
  EXPECT_EQ(code, Code::kShuttingDown);
  EXPECT_THROWS_MESSAGE(look_.Look(tracking::GazeDirection{0, 0}, far, [](auto&) {}), GazeRequestError,
                        "gazed is shutting down");
}

TEST_F(GazeStageTest, RunTimeSettingsAreCheckedThenShown) {
  EXPECT_THROWS_MESSAGE(stage_.SetParams(-1.0, std::nullopt, std::nullopt), std::invalid_argument,
                        "trajectory times: eye_trajectory_s -1 is not > 0");
  stage_.SetParams(0.3, 0.9, 0.5);
  const GazeSnapshot s = stage_.Snapshot();
  EXPECT_DOUBLE_EQ(s.eye_trajectory_s, 0.3);
  EXPECT_DOUBLE_EQ(s.neck_trajectory_s, 0.9);
  EXPECT_DOUBLE_EQ(s.vor_gain, 0.5);
}

TEST(CameraPinholeTest, IsTheModelTheSimulatedEyesRenderWith) {
  CameraOptions camera;
  camera.fov_deg = 50;
  const tracking::Pinhole pinhole = PinholeOf(camera, cv::Size(640, 480));
  const render::CameraModel eye = render::CameraModel::FromFieldOfView(640, 480, Rad(50));
  EXPECT_EQ(pinhole.width, eye.width);
  EXPECT_EQ(pinhole.height, eye.height);
  EXPECT_DOUBLE_EQ(pinhole.fx, eye.fx);
  EXPECT_DOUBLE_EQ(pinhole.fy, eye.fy);
  EXPECT_DOUBLE_EQ(pinhole.cx, eye.cx);
  EXPECT_DOUBLE_EQ(pinhole.cy, eye.cy);
}

TEST(HeadPoseStageTest, EstimatesEachFrameOnItsWorkerAndNumbersThem) {
  DdsParticipant dds(LoopbackDds());
  HeadPoseStage stage(dds, "left_eye", "flat-track", tracking::Pinhole{});
  EXPECT_FALSE(stage.Latest().has_value());
  stage.OnFrame(Image(5'000'000, 41));
  const std::optional<HeadPoseSample> sample = stage.WaitNewer(0, std::chrono::steady_clock::now() + 30s);
  ASSERT_TRUE(sample.has_value());
  EXPECT_EQ(sample->count, 1u);
  EXPECT_EQ(sample->stamp_ns, 5'000'000);
  EXPECT_EQ(sample->frame_sequence, 41u);
  EXPECT_FALSE(sample->estimate.tracked) << "random noise holds no head";
}

}  // namespace
}  // namespace gazed
