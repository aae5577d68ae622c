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

TEST(FlatTrackSequenceTest, TracksARenderedHeadWithBoundedError) {
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 1);
  const render::HeadModel model;
  const auto catalogue = render::LoadFaceCatalogue(render::DefaultFaceCatalogue());
  // grace_hopper comes with Debian's python-matplotlib-data; nothing to fetch.
  const cv::Mat texture = render::LoadHeadTexture(render::FindFace(catalogue, "grace_hopper", ""), model);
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
  EXPECT_LT(err.mae[0], 8) << "yaw";
  EXPECT_LT(err.mae[1], 12) << "pitch";
  EXPECT_LT(err.mae[2], 6) << "roll";
}

}  // namespace
}  // namespace gazed::headpose
