// flattrack-eval's two figures beside the mean error: the first pose's own error, and the
// error binned by the tracker's confidence.
#include "clients/flattrack_eval/pose_diagnostics.h"

#include <sstream>
#include <vector>

#include <gtest/gtest.h>

namespace gazed::flattrack_eval {
namespace {

using headpose::EulerDeg;

TEST(FirstPoseErrorsTest, TheFirstFrameWithAPoseIsScoredWithoutRebasing) {
  TrackerRun run;
  run.poses = {{0, 0, 0}, {0, 0, 0}, {1, 2, 3}};
  run.valid = {false, true, true};
  const std::vector<EulerDeg> truth{{9, 9, 9}, {4, -6, 2}, {1, 2, 3}};
  FirstPoseErrors errors;
  errors.Add(run, truth);
  TrackerRun never;
  never.poses = run.poses;
  never.valid = {false, false, false};
  errors.Add(never, truth);
  EXPECT_EQ(errors.Summary(), "yaw 4.00, pitch 6.00, roll 2.00, mean 4.00 deg, at frame 1.0 on average (1 of 2 sequences)");
}

TEST(ErrorByConfidenceTest, EachFrameWithAPoseFallsInTheBinOfItsConfidence) {
  TrackerRun run;
  run.poses = {{0, 0, 0}, {2, 0, 0}, {8, 0, 0}, {8, 0, 0}};
  run.valid = {true, true, true, false};
  run.confidence = {1.0, 0.9, 0.1, 0.1};
  const std::vector<EulerDeg> truth(4);
  ErrorByConfidence bins(2);
  bins.Add(run, truth);
  std::ostringstream out;
  bins.Print(out);
  EXPECT_EQ(out.str(),
            "  [0.00, 0.50)       1 frames: yaw 8.00, pitch 0.00, roll 0.00, mean 2.67 deg\n"
            "  [0.50, 1.00]       2 frames: yaw 1.00, pitch 0.00, roll 0.00, mean 0.33 deg\n");
}

}  // namespace
}  // namespace gazed::flattrack_eval
