// FlatTrack end to end on a rendered head-pose sequence (bu-generate's renderer: the
// project's head model wearing a face photograph, BU layout and motion ranges).

#include <cmath>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include "clients/bu_generate/sequence_generator.h"
#include "headpose/flat_track.h"
#include "headpose/pose_evaluation.h"

namespace gazed::headpose {
namespace {

// grace_hopper comes with Debian's python-matplotlib-data; nothing to fetch.
cv::Mat GraceHopper(const render::HeadModel& model) {
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 1);
  const auto catalogue = render::LoadFaceCatalogue(render::DefaultFaceCatalogue());
  return render::LoadHeadTexture(render::FindFace(catalogue, "grace_hopper", ""), model);
}

// bu-generate's seed 3 (translation the dominant motion; yaw, pitch and roll smaller), rendered.
struct RenderedSequence {
  std::vector<cv::Mat> frames;
  std::vector<EulerDeg> truth;
  FlatTrackOptions params;  // with the renderer's focal length
};

RenderedSequence RenderSeed3(int frames) {
  const render::HeadModel model;
  bu_generate::SequenceOptions options;
  options.frames = frames;
  options.seed = 3;
  bu_generate::SequenceRenderer renderer(options, model, GraceHopper(model));
  RenderedSequence sequence;
  sequence.params.focal_px = renderer.focal_px();
  for (const BuPoseRow& row : bu_generate::MakeTrajectory(options))
    sequence.frames.push_back(renderer.Render(row)), sequence.truth.push_back(row.angles);
  return sequence;
}

TEST(FlatTrackSequenceTest, TracksARenderedHeadWithBoundedError) {
  const RenderedSequence sequence = RenderSeed3(150);
  FlatTrack tracker(sequence.params);
  std::vector<EulerDeg> estimate;
  int tracked = 0, reinitialisations = 0;
  for (const cv::Mat& frame : sequence.frames) {
    const HeadPoseEstimate e = tracker.Track(frame);
    tracked += e.tracked;
    reinitialisations += e.reinitialised;
    estimate.push_back(e.oriented ? e.euler : EulerDeg{});
    ASSERT_GE(e.confidence, 0);
    ASSERT_LE(e.confidence, 1);
  }
  EXPECT_GE(tracked, 150 * 9 / 10);
  EXPECT_GE(reinitialisations, 1);
  const AxisErrors err = EvaluatePoses(estimate, sequence.truth);
  RecordProperty("yaw_mae", std::to_string(err.mae[0]));
  RecordProperty("pitch_mae", std::to_string(err.mae[1]));
  RecordProperty("roll_mae", std::to_string(err.mae[2]));
  // Measured 0.8 / 0.5 / 0.5; the thesis' floor is 5 deg yaw and roll, 10 pitch.
  EXPECT_LT(err.mae[0], 3) << "yaw";
  EXPECT_LT(err.mae[1], 3) << "pitch";
  EXPECT_LT(err.mae[2], 2) << "roll";
}

// An eye that turns (the robot's, following the person) moves the whole image: seed 3
// rendered larger and seen through a window that sways as an eye in pursuit and jumps four
// times by 35 to 60 px from one frame to the next (a saccade turns the robot's eye by up
// to 5 deg, 60 px at 640x480, in a frame). Told each frame's turn, flat-track carries the
// head and the background with it; taking the camera for still, it reads each jump as the
// head's motion.
TEST(FlatTrackSequenceTest, ACameraThatTurnsIsFollowedWhenItsTurnIsKnown) {
  const render::HeadModel model;
  bu_generate::SequenceOptions options;
  options.frames = 150;
  options.seed = 3;
  options.size = {400, 300};
  bu_generate::SequenceRenderer renderer(options, model, GraceHopper(model));
  const cv::Size view(320, 240);
  // The window's corner in the rendered frame, from each of these frames on.
  const std::vector<std::pair<int, cv::Point2f>> stops = {{0, {40, 30}}, {20, {70, 45}}, {50, {10, 15}},
                                                         {80, {60, 50}}, {110, {20, 10}}};
  std::vector<cv::Point2f> corner;
  for (int k = 0; k < options.frames; ++k) {
    size_t i = 0;
    while (i + 1 < stops.size() && stops[i + 1].first <= k) ++i;
    const cv::Point2f sway(8 * std::sin(2 * CV_PI * k / 50), 4 * std::sin(2 * CV_PI * k / 37));
    corner.push_back(stops[i].second + sway);
  }
  FlatTrackOptions params;
  params.focal_px = renderer.focal_px();
  std::vector<cv::Mat> frames;
  std::vector<EulerDeg> truth;
  int k = 0;
  for (const BuPoseRow& row : bu_generate::MakeTrajectory(options)) {
    const cv::Mat rendered = renderer.Render(row);
    frames.push_back(rendered(cv::Rect(cv::Point(corner[k++]), view)).clone());
    truth.push_back(row.angles);
  }
  int tracked[2] = {0, 0}, oriented[2] = {0, 0};
  double mean[2] = {0, 0};
  for (const bool told : {false, true}) {
    FlatTrack tracker(params);
    std::vector<EulerDeg> estimate;
    for (k = 0; k < options.frames; ++k) {
      const cv::Point2f shift = k == 0 ? cv::Point2f() : corner[k - 1] - corner[k];
      const CameraMotion turn = told ? CameraMotion(1, 0, shift.x, 0, 1, shift.y, 0, 0, 1) : StillCamera();
      const HeadPoseEstimate e = tracker.Track(frames[static_cast<size_t>(k)], turn);
      tracked[told] += e.tracked;
      oriented[told] += e.oriented;
      estimate.push_back(e.oriented ? e.euler : EulerDeg{});
    }
    const AxisErrors err = EvaluatePoses(estimate, truth);
    mean[told] = (err.mae[0] + err.mae[1] + err.mae[2]) / 3;
    std::printf("camera turn %s: tracked %d, oriented %d of %d frames, mean error %.2f deg\n",
                told ? "told" : "not told", tracked[told], oriented[told], options.frames, mean[told]);
  }
  // Measured: told, 150 of 150 frames oriented and 1.71 deg; not told, 122 and 3.30.
  EXPECT_GE(oriented[true], options.frames * 9 / 10);
  EXPECT_LT(mean[true], 3.0);
  EXPECT_LT(mean[true], mean[false]);
}

// Nothing moves, so image differencing finds no body: the face cascade seeds the outline
// and the frontal head is oriented at once.
TEST(FlatTrackSequenceTest, AStillFrontalHeadIsFoundAndOriented) {
  const render::HeadModel model;
  bu_generate::SequenceOptions options;
  options.frames = 10;
  bu_generate::SequenceRenderer renderer(options, model, GraceHopper(model));
  FlatTrackOptions params;
  params.focal_px = renderer.focal_px();
  FlatTrack tracker(params);
  const cv::Mat frame = renderer.Render(bu_generate::MakeTrajectory(options).front());
  HeadPoseEstimate e = tracker.Track(frame);
  // The full-frame face that seeds the outline also backs the first frontal test.
  EXPECT_TRUE(e.oriented) << "oriented on the first frame";
  int reinitialisations = e.reinitialised;  // each needs the cascade's box
  for (int i = 1; i < options.frames; ++i) reinitialisations += (e = tracker.Track(frame)).reinitialised;
  ASSERT_TRUE(e.tracked);
  EXPECT_GE(reinitialisations, 1);
  EXPECT_TRUE(e.oriented);
  EXPECT_NEAR(e.euler.yaw, 0, 5);
  EXPECT_NEAR(e.euler.pitch, 0, 5);
  EXPECT_NEAR(e.euler.roll, 0, 5);
  EXPECT_NEAR(tracker.state().outline.center.x, frame.cols / 2.0, frame.cols / 8.0);
}

// A frontal detection soon after the last one moves the surface frame only part of the way
// (frontal_weight_frames); moving it all the way each time, as the thesis does, adds the
// measurement's error at every detection.
TEST(FlatTrackSequenceTest, WeighingFrontalDetectionsBeatsTakingEachWhole) {
  const RenderedSequence sequence = RenderSeed3(150);
  double mean[2] = {0, 0};
  for (const bool weighed : {false, true}) {
    FlatTrackOptions params = sequence.params;
    if (!weighed) params.frontal_weight_frames = 0;
    FlatTrack tracker(params);
    std::vector<EulerDeg> estimate;
    for (const cv::Mat& frame : sequence.frames) {
      const HeadPoseEstimate e = tracker.Track(frame);
      estimate.push_back(e.oriented ? e.euler : EulerDeg{});
    }
    const AxisErrors err = EvaluatePoses(estimate, sequence.truth);
    mean[weighed] = (err.mae[0] + err.mae[1] + err.mae[2]) / 3;
  }
  RecordProperty("whole_mean_mae", std::to_string(mean[false]));
  RecordProperty("weighed_mean_mae", std::to_string(mean[true]));
  EXPECT_LT(mean[true], mean[false]);  // measured 0.61 against 1.52
  FlatTrackOptions bad;
  bad.frontal_weight_frames = -1;
  EXPECT_THROW(FlatTrack{bad}, std::invalid_argument);
}

// reinitialise = false: the first frontal detection sets the surface frame, no later one.
TEST(FlatTrackSequenceTest, WithoutReinitialisationOnlyTheFirstFrontalPoseCounts) {
  const RenderedSequence sequence = RenderSeed3(60);
  int counts[2] = {0, 0};
  for (const bool reinitialise : {true, false}) {
    FlatTrackOptions params = sequence.params;
    params.reinitialise = reinitialise;
    FlatTrack tracker(params);
    for (const cv::Mat& frame : sequence.frames) counts[reinitialise] += tracker.Track(frame).reinitialised;
  }
  EXPECT_EQ(counts[false], 1);
  EXPECT_GT(counts[true], 1) << "a near-frontal sequence re-initialises more than once";
}

}  // namespace
}  // namespace gazed::headpose
