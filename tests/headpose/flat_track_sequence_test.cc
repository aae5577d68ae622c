// FlatTrack end to end on a rendered head-pose sequence (bu-generate's renderer: the
// project's head model wearing a face photograph, BU layout and motion ranges).

#include <cmath>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include "bu_generate/sequence_generator.h"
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

TEST(FlatTrackSequenceTest, TracksARenderedHeadWithBoundedError) {
  const render::HeadModel model;
  const cv::Mat texture = GraceHopper(model);
  bu_generate::SequenceOptions options;
  options.frames = 150;
  options.seed = 3;  // translation the dominant motion, yaw, pitch and roll smaller
  const std::vector<BuPoseRow> truth_rows = bu_generate::MakeTrajectory(options);
  bu_generate::SequenceRenderer renderer(options, model, texture);

  FlatTrackParams params;
  params.focal_px = renderer.focal_px();
  FlatTrack tracker(params);
  std::vector<EulerDeg> estimate, truth;
  int tracked = 0, reinitialisations = 0;
  for (const BuPoseRow& row : truth_rows) {
    const HeadPoseEstimate e = tracker.Track(renderer.Render(row));
    tracked += e.tracked;
    reinitialisations += e.reinitialised;
    estimate.push_back(e.oriented ? e.euler : EulerDeg{});
    truth.push_back(row.angles);
    ASSERT_GE(e.confidence, 0);
    ASSERT_LE(e.confidence, 1);
  }
  EXPECT_GE(tracked, options.frames * 9 / 10);
  EXPECT_GE(reinitialisations, 1);
  const AxisErrors err = EvaluatePoses(estimate, truth);
  RecordProperty("yaw_mae", std::to_string(err.mae[0]));
  RecordProperty("pitch_mae", std::to_string(err.mae[1]));
  RecordProperty("roll_mae", std::to_string(err.mae[2]));
  // Measured 2.0 / 1.8 / 0.7; the bounds are the thesis' floor (5 deg yaw and roll, 10 pitch)
  // or tighter.
  EXPECT_LT(err.mae[0], 5) << "yaw";
  EXPECT_LT(err.mae[1], 6) << "pitch";
  EXPECT_LT(err.mae[2], 3) << "roll";
}

}  // namespace
}  // namespace gazed::headpose

namespace gazed::headpose {
namespace {

// Nothing moves, so image differencing finds no body: the face cascade seeds the outline
// and the frontal head is oriented at once.
TEST(FlatTrackSequenceTest, AStillFrontalHeadIsFoundAndOriented) {
  const render::HeadModel model;
  bu_generate::SequenceOptions options;
  options.frames = 10;
  bu_generate::SequenceRenderer renderer(options, model, GraceHopper(model));
  FlatTrackParams params;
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

// reinitialise = false: the first frontal detection sets the surface frame, no later one.
TEST(FlatTrackSequenceTest, WithoutReinitialisationOnlyTheFirstFrontalPoseCounts) {
  const render::HeadModel model;
  bu_generate::SequenceOptions options;
  options.frames = 60;
  options.seed = 3;
  bu_generate::SequenceRenderer renderer(options, model, GraceHopper(model));
  const std::vector<BuPoseRow> rows = bu_generate::MakeTrajectory(options);
  int counts[2] = {0, 0};
  for (const bool reinitialise : {true, false}) {
    FlatTrackParams params;
    params.focal_px = renderer.focal_px();
    params.reinitialise = reinitialise;
    FlatTrack tracker(params);
    for (const BuPoseRow& row : rows) counts[reinitialise] += tracker.Track(renderer.Render(row)).reinitialised;
  }
  EXPECT_EQ(counts[false], 1);
  EXPECT_GT(counts[true], 1) << "a near-frontal sequence re-initialises more than once";
}

}  // namespace
}  // namespace gazed::headpose
