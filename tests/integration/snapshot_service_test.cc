// What the running gazed sees, as a client asks for it: GetSnapshot over gRPC on the
// simulated robot, paused so the pair is known, and `gazectl snapshot` writing its PNGs.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "gaze/v1/gaze.grpc.pb.h"
#include "tests/integration/gazed_fixture.h"

namespace gazed::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 320, kHeight = 240;  // the simulated eyes' default

// A paused simulated robot, so nothing is seen until a test steps it.
class SnapshotServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    gazed_ = std::make_unique<GazedProcess>(std::vector<std::string>{
        "--set", "camera.source=sim", "--set", "sim.mode=paused", "--set", "egomap.path=:memory:"});
    ASSERT_TRUE(gazed_->serving()) << gazed_->process().Stderr();
    stub_ = gaze::v1::Gaze::NewStub(gazed_->channel());
    dir_ = fs::temp_directory_path() / ("snapshot_service_test_" + std::to_string(getpid()));
  }
  void TearDown() override {
    gazed_.reset();
    fs::remove_all(dir_);
  }

  grpc::Status GetSnapshot(gaze::v1::Snapshot* snapshot) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    return stub_->GetSnapshot(&context, {}, snapshot);
  }

  // Steps a few frames and waits (up to 15 s) until the gaze has processed a pair of them.
  gaze::v1::Snapshot StepAndSnapshot() {
    grpc::ClientContext context;
    gaze::v1::StepSimRequest step;
    step.set_steps(200);  // 6 frames at the eyes' 30 Hz
    gaze::v1::SimClock clock;
    const grpc::Status stepped = stub_->StepSim(&context, step, &clock);
    EXPECT_TRUE(stepped.ok()) << stepped.error_message();
    gaze::v1::Snapshot snapshot;
    AwaitStereoPair(*stub_, std::chrono::seconds(15), &snapshot);
    return snapshot;
  }

  std::unique_ptr<GazedProcess> gazed_;
  std::unique_ptr<gaze::v1::Gaze::Stub> stub_;
  fs::path dir_;
};

cv::Mat Decode(const std::string& png) {
  return cv::imdecode(cv::Mat(1, static_cast<int>(png.size()), CV_8UC1, const_cast<char*>(png.data())),
                      cv::IMREAD_COLOR);
}

// An image of the simulated eyes' size whose pixels are not all alike.
void ExpectAPicture(const cv::Mat& image, const std::string& what) {
  ASSERT_FALSE(image.empty()) << what << " does not decode";
  EXPECT_EQ(image.cols, kWidth) << what;
  EXPECT_EQ(image.rows, kHeight) << what;
  cv::Scalar mean, stddev;
  cv::meanStdDev(image, mean, stddev);
  EXPECT_GT(stddev[0] + stddev[1] + stddev[2], 5.0) << what << " is (nearly) one colour";
}

TEST_F(SnapshotServiceTest, BeforeThePairIsSeenItSaysHowToGetOne) {
  gaze::v1::Snapshot snapshot;
  const grpc::Status status = GetSnapshot(&snapshot);
  EXPECT_EQ(status.error_code(), grpc::StatusCode::FAILED_PRECONDITION);
  EXPECT_NE(status.error_message().find("no stereo pair seen yet"), std::string::npos) << status.error_message();
  EXPECT_NE(status.error_message().find("gazectl sim step --frames 1"), std::string::npos) << status.error_message();
}

TEST_F(SnapshotServiceTest, GivesBothEyesTheAttentionMapAndTheTargetAsPngsOfTheLatestPair) {
  const gaze::v1::Snapshot snapshot = StepAndSnapshot();
  ASSERT_FALSE(snapshot.left_png().empty()) << "no snapshot within 15 s of stepping";
  EXPECT_EQ(snapshot.width(), static_cast<uint32_t>(kWidth));
  EXPECT_EQ(snapshot.height(), static_cast<uint32_t>(kHeight));
  EXPECT_GT(snapshot.time_s(), 0.0);
  EXPECT_LE(snapshot.time_s(), 0.2 + 1e-6) << "no later than the steps taken";
  EXPECT_NEAR(static_cast<double>(snapshot.stamp().seconds()) + snapshot.stamp().nanos() * 1e-9, snapshot.time_s(), 0.002)
      << "the simulated eyes are stamped with sim time";
  EXPECT_FALSE(snapshot.tracker_state().empty());

  const cv::Mat left = Decode(snapshot.left_png()), right = Decode(snapshot.right_png());
  const cv::Mat attention = Decode(snapshot.attention_png()), target = Decode(snapshot.target_png());
  ExpectAPicture(left, "left");
  ExpectAPicture(right, "right");
  ExpectAPicture(attention, "attention");
  ExpectAPicture(target, "target");
  if (left.empty() || right.empty() || target.empty()) return;
  EXPECT_GT(cv::norm(left, right, cv::NORM_L1), 0.0) << "two eyes, two views";
  EXPECT_GT(cv::norm(left, target, cv::NORM_L1), 0.0) << "the target image is the left eye marked";
}

TEST_F(SnapshotServiceTest, GazectlSnapshotWritesThePngsIntoADirectoryItCreates) {
  StepAndSnapshot();
  const fs::path out = dir_ / "new" / "dir";
  const Completed run = testing::Run({GAZECTL_BINARY, "--address", gazed_->address(), "snapshot", "--out", out.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("t = "), std::string::npos) << run.out;
  for (const char* name : {"left.png", "right.png", "attention.png", "target.png"}) {
    const fs::path path = out / name;
    EXPECT_NE(run.out.find(path.string()), std::string::npos) << "says where " << name << " went: " << run.out;
    ExpectAPicture(cv::imread(path.string()), path.string());
  }
}

TEST(SnapshotCommandLineTest, AnOutDirectoryUnderARegularFileFailsWithAMessage) {
  const fs::path file = fs::temp_directory_path() / ("snapshot_service_test_file_" + std::to_string(getpid()));
  std::ofstream(file) << "not a directory";
  // Nothing listens there: the directory is checked before gazed is asked.
  const Completed run = testing::Run({GAZECTL_BINARY, "--address", "127.0.0.1:" + std::to_string(FreePort()),
                                      "snapshot", "--out", (file / "sub").string()});
  fs::remove(file);
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_NE(run.err.find("cannot create the --out directory '" + (file / "sub").string() + "'"), std::string::npos)
      << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;

  const Completed usage = testing::Run({GAZECTL_BINARY, "snapshot", "--out"});
  EXPECT_EQ(usage.exit_code, 2) << usage.err;
}

}  // namespace
}  // namespace gazed::testing
