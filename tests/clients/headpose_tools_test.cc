// bu-generate, flattrack-eval and sim-snapshot as a user runs them: a small generated
// dataset in the BU layout, evaluated by both trackers, with the table, CSVs and PNGs they
// promise; and the flags the three share.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "clients/bu_generate/sequence_generator.h"
#include "clients/flattrack_eval/evaluation_report.h"
#include "clients/flattrack_eval/tracker_runs.h"
#include "clients/flattrack_eval/video_hold.h"
#include "headpose/bu_dataset.h"
#include "headpose/fused/fused_head_pose.h"
#include "robot_sim/render/head_model.h"
#include "tests/support/subprocess.h"

namespace gazed {
namespace {

namespace fs = std::filesystem;

class HeadposeToolsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 1);
    dir_ = fs::temp_directory_path() / ("headpose_tools_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST(SequenceGeneratorTest, TrajectoryStartsFrontalStaysInRangeAndIsDeterministic) {
  bu_generate::SequenceOptions options;
  for (uint32_t seed = 1; seed <= 5; ++seed) {
    options.seed = seed;
    const auto rows = bu_generate::MakeTrajectory(options);
    ASSERT_EQ(rows.size(), 200u);
    EXPECT_NEAR(rows[0].angles.yaw, 0, 1e-9);
    double max_yaw = 0, max_pitch = 0, max_roll = 0;
    for (const auto& r : rows) {
      max_yaw = std::max(max_yaw, std::abs(r.angles.yaw));
      max_pitch = std::max(max_pitch, std::abs(r.angles.pitch));
      max_roll = std::max(max_roll, std::abs(r.angles.roll));
    }
    EXPECT_LE(max_yaw, options.max_yaw_deg);
    EXPECT_LE(max_pitch, options.max_pitch_deg);
    EXPECT_LE(max_roll, options.max_roll_deg);
    // Seeds 1..3 lead with pitch, roll, translation; 5 with yaw; 4 moves every axis widely.
    if (seed % 5 == 0 || seed % 5 == 4) {
      EXPECT_GT(max_yaw, 0.5 * options.max_yaw_deg) << "seed " << seed;
    }
    EXPECT_EQ(bu_generate::MakeTrajectory(options)[77].angles.roll, rows[77].angles.roll);
  }
}

TEST(SequenceGeneratorTest, OptionsNameEachFieldOutOfRange) {
  bu_generate::SequenceOptions options;
  EXPECT_TRUE(options.IsValid(nullptr));
  options.frames = 0;
  options.horizontal_fov_deg = 180;
  options.max_depth_change_m = 0.75;
  options.ambient = 1.2;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "frames 0 is not > 0; horizontal_fov_deg 180 is not in (0, 180); "
                   "max_depth_change_m 0.75 is not in [0, distance_m 0.75); ambient 1.2 is not in [0, 1]");
  EXPECT_THROW(bu_generate::MakeTrajectory(options), std::invalid_argument);
}

TEST(FlattrackEvalTest, OptionsNameEachFieldOutOfRange) {
  std::ostringstream out;
  flattrack_eval::EvaluationOptions evaluation;  // the defaults name no data, output or tracker
  std::string error;
  EXPECT_FALSE(evaluation.IsValid(&error));
  EXPECT_EQ(error, "data_dir '' is not a directory; out_dir '' is not a directory; "
                   "run_flat_track, run_landmarks and run_fused are all false: no tracker to run");
  evaluation.data_dir = "data";
  evaluation.out_dir = "out";
  evaluation.run_landmarks = true;
  EXPECT_TRUE(evaluation.IsValid(&error)) << error;
  evaluation.loop_iterations = 0;
  evaluation.focal_px = -1;
  EXPECT_FALSE(evaluation.IsValid(&error));
  EXPECT_EQ(error, "loop_iterations 0 is not >= 1; focal_px -1 is not > 0");
  EXPECT_THROW(flattrack_eval::RunEvaluation(evaluation, out), std::invalid_argument);

  flattrack_eval::VideoHoldOptions video;  // the defaults name no video or output
  EXPECT_FALSE(video.IsValid(&error));
  EXPECT_EQ(error, "video_path '' is not a file; out_dir '' is not a directory");
  video.video_path = "talking_face.mp4";
  video.out_dir = "out";
  EXPECT_TRUE(video.IsValid(&error)) << error;
  video.width = 8;
  video.check_every = 0;
  EXPECT_FALSE(video.IsValid(&error));
  EXPECT_EQ(error, "width 8 is not in [16, 4096]; check_every 0 is not > 0");
  EXPECT_THROW(flattrack_eval::RunVideoHold(video, {}, out), std::invalid_argument);
}

TEST_F(HeadposeToolsTest, GeneratorWritesTheBuLayoutAndTheEvaluatorScoresIt) {
  const testing::Completed generated = testing::Run(
      {BU_GENERATE_BINARY, "--out", dir_.string(), "--sequences", "2", "--frames", "40", "--faces", "grace_hopper"},
      std::chrono::seconds(120));
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  const std::vector<headpose::BuSequence> sequences = headpose::ListBuSequences(dir_.string());
  ASSERT_EQ(sequences.size(), 2u);
  EXPECT_EQ(sequences[0].name, "jam1");
  EXPECT_EQ(sequences[1].name, "jim1");
  EXPECT_EQ(headpose::ReadBuTruth(sequences[0].truth_path, 40).size(), 40u);

  const fs::path out = dir_ / "eval";
  const testing::Completed eval =
      testing::Run({FLATTRACK_EVAL_BINARY, "--data", dir_.string(), "--out", out.string()}, std::chrono::seconds(240));
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  EXPECT_NE(eval.out.find("jam1"), std::string::npos) << eval.out;
  EXPECT_NE(eval.out.find("overall"), std::string::npos) << eval.out;
  EXPECT_NE(eval.out.find("flat-track / landmarks"), std::string::npos) << eval.out;
  EXPECT_NE(eval.out.find("fused / landmarks"), std::string::npos) << eval.out;
  EXPECT_NE(eval.out.find("the first pose, against the truth"), std::string::npos) << eval.out;
  EXPECT_NE(eval.out.find("error by the tracker's confidence"), std::string::npos) << eval.out;
  for (const char* file : {"summary.csv", "jam1.csv", "jam1_pose.png", "jam1_frames.png", "jim1_pose.png"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  std::ifstream per_frame(out / "jam1.csv");
  int lines = 0;
  for (std::string line; std::getline(per_frame, line);) ++lines;
  EXPECT_EQ(lines, 41) << "a header and a row per frame";

  // The same video as one with no truth: the landmark baseline runs beside flat-track.
  const fs::path video_out = dir_ / "video";
  const testing::Completed video = testing::Run(
      {FLATTRACK_EVAL_BINARY, "--video", sequences[0].video_path, "--out", video_out.string()}, std::chrono::seconds(240));
  ASSERT_EQ(video.exit_code, 0) << video.err;
  EXPECT_NE(video.out.find("agreement with the landmark baseline"), std::string::npos) << video.out;
  EXPECT_NE(video.out.find("within the thesis' floor"), std::string::npos) << video.out;
  for (const char* file : {"video_timeline.png", "video_poses.csv", "video_frames.png"})
    EXPECT_TRUE(fs::exists(video_out / file)) << file;
  std::ifstream poses(video_out / "video_poses.csv");
  lines = 0;
  for (std::string line; std::getline(poses, line);) ++lines;
  EXPECT_EQ(lines, 41) << "a header and a row per frame";
}

// The fused filter on a generated head: anchored once, then carried and corrected on every
// frame; on frames with no head it holds the pose at falling confidence, then drops it.
TEST_F(HeadposeToolsTest, TheFusedPoseIsAnchoredOnceHeldWithoutAHeadThenDropped) {
  const testing::Completed generated = testing::Run(
      {BU_GENERATE_BINARY, "--out", dir_.string(), "--sequences", "1", "--frames", "40", "--faces", "grace_hopper"},
      std::chrono::seconds(120));
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  const std::vector<cv::Mat> frames = flattrack_eval::ReadVideo((dir_ / "jam1.avi").string());
  headpose::FusedHeadPoseOptions options;
  options.flat_track.focal_px = options.landmarks.focal_px.emplace(343.1);
  headpose::FusedHeadPose fused(options);
  int found = 0, anchored = 0, supported = 0;
  for (const cv::Mat& frame : frames) {
    const headpose::FusedPose pose = fused.Track(frame);
    found += pose.found;
    anchored += pose.anchored;
    supported += pose.carried || pose.corrected;
  }
  EXPECT_GE(found, 38);
  EXPECT_EQ(anchored, 1);
  EXPECT_EQ(supported, found);

  const cv::Mat wall(frames[0].size(), CV_8UC3, cv::Scalar(128, 128, 128));
  double confidence = 1.1;
  for (int i = 0; i < options.hold_frames; ++i) {
    const headpose::FusedPose held = fused.Track(wall);
    ASSERT_TRUE(held.found) << "held frame " << i;
    EXPECT_FALSE(held.carried || held.corrected);
    EXPECT_LT(held.confidence, confidence);
    confidence = held.confidence;
  }
  EXPECT_FALSE(fused.Track(wall).found) << "held past hold_frames";
}

TEST_F(HeadposeToolsTest, HelpPrintsUsageAndWritesNothing) {
  for (const char* tool : {BU_GENERATE_BINARY, FLATTRACK_EVAL_BINARY, SIM_SNAPSHOT_BINARY}) {
    for (const char* help : {"--help", "-h"}) {
      const testing::Completed run = testing::Run({"/bin/sh", "-c", "cd '" + dir_.string() + "' && exec " + tool + " " + help});
      EXPECT_EQ(run.exit_code, 0) << tool << " " << help << ": " << run.err;
      EXPECT_EQ(run.out.rfind("usage: ", 0), 0u) << tool << " " << help << ": " << run.out;
    }
    const testing::Completed bogus = testing::Run({tool, "--bogus"});
    EXPECT_EQ(bogus.exit_code, 2) << tool;
    EXPECT_NE(bogus.err.find("unknown option '--bogus'"), std::string::npos) << bogus.err;
  }
  EXPECT_TRUE(fs::is_empty(dir_)) << "a tool wrote into the working directory";
}

TEST_F(HeadposeToolsTest, SimSnapshotCreatesItsOutputDirectory) {
  const fs::path out = dir_ / "new" / "snapshots";
  const testing::Completed run = testing::Run({SIM_SNAPSHOT_BINARY, "--out", out.string(), "--seconds", "0.05"},
                                              std::chrono::seconds(120));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  for (const char* file : {"left_eye.png", "left_eye_ids.png", "right_eye.png", "right_eye_ids.png"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
  EXPECT_EQ(testing::Run({SIM_SNAPSHOT_BINARY, "--seconds", "soon"}).exit_code, 2);
}

TEST_F(HeadposeToolsTest, FlattrackEvalWritesToTheUserCacheByDefault) {
  const testing::Completed generated = testing::Run(
      {BU_GENERATE_BINARY, "--out", (dir_ / "data").string(), "--sequences", "1", "--frames", "12", "--faces",
       "grace_hopper"},
      std::chrono::seconds(120));
  ASSERT_EQ(generated.exit_code, 0) << generated.err;
  const fs::path cache = dir_ / "cache", work = dir_ / "work";
  fs::create_directories(work);
  const testing::Completed eval = testing::Run(
      {"/usr/bin/env", "XDG_CACHE_HOME=" + cache.string(), "/bin/sh", "-c",
       "cd '" + work.string() + "' && exec " FLATTRACK_EVAL_BINARY " --trackers flat-track --data '" +
           (dir_ / "data").string() + "'"},
      std::chrono::seconds(120));
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  const fs::path out = cache / "gazed" / "flattrack-eval";
  EXPECT_TRUE(fs::exists(out / "summary.csv"));
  EXPECT_NE(eval.out.find("flattrack-eval: CSVs and PNGs in " + out.string() + "\n"), std::string::npos) << eval.out;
  EXPECT_TRUE(fs::is_empty(work)) << "nothing in the working directory";
}

// A photograph behind the head instead of the drawn clutter: the wall shows its texture,
// and a photo that cannot be read is named.
TEST_F(HeadposeToolsTest, ABackgroundPhotoIsOnTheWallBehindTheHead) {
  const render::HeadModel model;
  const auto catalogue = render::LoadFaceCatalogue(render::DefaultFaceCatalogue());
  const cv::Mat texture = render::LoadHeadTexture(render::FindFace(catalogue, "grace_hopper", ""), model);
  const headpose::BuPoseRow frontal = bu_generate::MakeTrajectory({}).front();
  bu_generate::SequenceOptions plain;
  plain.clutter = false;
  plain.noise_sigma = 0;
  bu_generate::SequenceOptions photo = plain;
  photo.background_photo = "/usr/share/doc/libdlib19.1/examples/mmod_cars_test_image.jpg";  // libdlib-dev
  const cv::Rect corner(0, 0, 60, 60);  // wall only: the head is in the middle
  cv::Scalar mean, plain_spread, photo_spread;
  cv::meanStdDev(bu_generate::SequenceRenderer(plain, model, texture).Render(frontal)(corner), mean, plain_spread);
  cv::meanStdDev(bu_generate::SequenceRenderer(photo, model, texture).Render(frontal)(corner), mean, photo_spread);
  EXPECT_LT(plain_spread[1], 2.0);
  EXPECT_GT(photo_spread[1], 10.0) << "the street photo's texture on the wall";

  photo.background_photo = (dir_ / "no_such_photo.jpg").string();
  try {
    bu_generate::SequenceRenderer renderer(photo, model, texture);
    ADD_FAILURE() << "a missing photo was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_photo.jpg"), std::string::npos) << e.what();
  }
}

TEST_F(HeadposeToolsTest, BadArgumentsAndMissingDataAreClearErrors) {
  const testing::Completed no_data = testing::Run({FLATTRACK_EVAL_BINARY, "--out", dir_.string()});
  EXPECT_EQ(no_data.exit_code, 2);
  EXPECT_NE(no_data.err.find("--data DIR (or --video FILE) is required"), std::string::npos) << no_data.err;
  const testing::Completed empty = testing::Run({FLATTRACK_EVAL_BINARY, "--data", dir_.string()});
  EXPECT_EQ(empty.exit_code, 1);
  EXPECT_NE(empty.err.find("no sequence in"), std::string::npos) << empty.err;
  const testing::Completed loop = testing::Run({FLATTRACK_EVAL_BINARY, "--data", dir_.string(), "--loop", "nan"});
  EXPECT_EQ(loop.exit_code, 2);
  const testing::Completed face =
      testing::Run({BU_GENERATE_BINARY, "--out", dir_.string(), "--faces", "nobody"});
  EXPECT_EQ(face.exit_code, 1);
  EXPECT_NE(face.err.find("no face called 'nobody'"), std::string::npos) << face.err;
}

}  // namespace
}  // namespace gazed
