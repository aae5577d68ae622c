// The gaze left alone on the default scene with its frames 0-200 ms late, as a loaded
// perception thread hands them over: it must keep looking around within reach. Truth (the
// id images of the frames the loop saw, the joints) scores; the loop never reads it.
#include <cstdio>
#include <map>

#include <gtest/gtest.h>

#include "common/units.h"
#include "tests/tracking/closed_loop.h"

namespace gazed::tracking {
namespace {

constexpr double kDeg = Rad(1);
constexpr double kAtLimitRad = 0.5 * kDeg;  // a joint this near a limit is at it

struct Soak {
  double longest_at_limit_s = 0, longest_saccade_s = 0, worst_reach_excess_deg = 0;
  int tracking_out_of_view_frames = 0, frames = 0;
  std::map<std::string, int> settled;  // "objects", "person", "elsewhere" -> frames
};

// Runs the loop alone for `seconds` with frames `latency_s` late.
Soak LeaveAlone(double latency_s, double seconds) {
  Egomap egomap(":memory:");
  JointAngles start{};
  At(start, Joint::kNeckTilt) = 20 * kDeg;  // looking at the table, as the robot starts
  ClosedLoop sim(GazeLoop::Options{}, start, &egomap);
  sim.set_frame_latency(latency_s);
  const GazeControllerOptions& o = sim.control().controller().options();
  const std::map<sim::HeadJoint, double> limits = {
      {sim::HeadJoint::kNeckPan, o.neck_pan_limit_rad}, {sim::HeadJoint::kNeckTilt, o.neck_tilt_limit_rad},
      {sim::HeadJoint::kEyeTilt, o.eye_limit_rad},      {sim::HeadJoint::kLeftEyePan, o.eye_limit_rad},
      {sim::HeadJoint::kRightEyePan, o.eye_limit_rad}};
  const double max_azimuth = (o.neck_pan_limit_rad + o.eye_limit_rad) / kDeg;
  std::map<sim::HeadJoint, double> at_limit_since;
  double saccade_since = -1;
  Soak soak;
  std::string target;
  uint16_t target_truth = 0;  // what the tracker's pixel showed when it took the target
  sim.Run(seconds, [&](const LoopResult& result) {
    ++soak.frames;
    const cv::Mat& ids = sim.delivered_ids();
    const TrackResult& track = result.track;
    if (track.state != TrackerState::kTracking) return;
    const uint16_t here = ids.at<uint16_t>(cv::Point(track.pixel));
    if (result.target != target) {
      target = result.target;
      target_truth = here;
    }
    // The thing it took is nowhere in the image it was given, yet it says "tracking".
    if (cv::countNonZero(ids == target_truth) == 0) ++soak.tracking_out_of_view_frames;
    const GazeController& c = sim.control().controller();
    if (c.mode() != GazeMode::kFixate || !c.eyes_done()) return;
    const uint16_t fovea = ids.at<uint16_t>(ids.rows / 2, ids.cols / 2);
    const bool object = fovea >= 1 && fovea <= 4;
    const bool person = fovea == sim::kPersonHeadTruthId || fovea == sim::kPersonTorsoTruthId;
    ++soak.settled[object ? "objects" : person ? "person" : "elsewhere"];
  }, [&] {
    const double t = sim.world().time_s();
    for (const auto& [joint, limit] : limits) {
      if (std::abs(sim.world().head_joint(joint).q_rad) < limit - kAtLimitRad) {
        at_limit_since.erase(joint);
      } else {
        const double since = at_limit_since.emplace(joint, t).first->second;
        soak.longest_at_limit_s = std::max(soak.longest_at_limit_s, t - since);
      }
    }
    if (sim.control().controller().mode() != GazeMode::kSaccade) {
      saccade_since = -1;
    } else {
      if (saccade_since < 0) saccade_since = t;
      soak.longest_saccade_s = std::max(soak.longest_saccade_s, t - saccade_since);
    }
    const GazeDirection gaze = DirectionOf(sim.world().X_WorldEye(sim::Eye::kLeft).linear().col(2));
    soak.worst_reach_excess_deg = std::max(soak.worst_reach_excess_deg, std::abs(gaze.azimuth_rad) / kDeg - max_azimuth);
  });
  return soak;
}

class GazeLatencyTest : public testing::TestWithParam<double> {};

TEST_P(GazeLatencyTest, LeftAloneTheGazeStaysWithinReachAndOffItsLimits) {
  const double latency = GetParam(), seconds = 40;
  Soak soak = LeaveAlone(latency, seconds);
  int settled = 0;
  for (const char* what : {"objects", "person", "elsewhere"}) settled += soak.settled[what];
  auto share = [&](const char* what) { return settled > 0 ? 100.0 * soak.settled[what] / settled : 0.0; };
  std::printf("frames %.0f ms late, %.0f s alone: longest at a joint limit %.2f s, longest saccade %.2f s, "
              "tracking a target out of view %d of %d frames; settled %d frames: %.0f%% objects, %.0f%% person, "
              "%.0f%% elsewhere\n",
              latency * 1000, seconds, soak.longest_at_limit_s, soak.longest_saccade_s,
              soak.tracking_out_of_view_frames, soak.frames, settled, share("objects"), share("person"),
              share("elsewhere"));
  EXPECT_LE(soak.longest_at_limit_s, 2.0);
  EXPECT_LE(soak.longest_saccade_s, 2.0);
  EXPECT_LE(soak.worst_reach_excess_deg, 0.0) << "the gaze left the head's stated reach";
  EXPECT_EQ(soak.tracking_out_of_view_frames, 0);
  EXPECT_GT(settled, soak.frames / 8) << "the gaze should rest on things, not wander";
}

INSTANTIATE_TEST_SUITE_P(FramesLate, GazeLatencyTest, testing::Values(0.0, 0.05, 0.1, 0.2),
                         [](const testing::TestParamInfo<double>& param) {
                           return std::to_string(static_cast<int>(param.param * 1000)) + "ms";
                         });

}  // namespace
}  // namespace gazed::tracking
