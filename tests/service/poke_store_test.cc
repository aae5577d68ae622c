// The poke store on real SQLite files: a record and its images round trip, numbers are
// never handed out twice, and a file that is not a store, or cannot be written, is named.
#include "service/behaviour/poke_store.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace gazed {
namespace {

namespace fs = std::filesystem;

class PokeStoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("poke_store_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static PokeRecord Done(uint64_t number) {
    PokeRecord r;
    r.number = number;
    r.stage = PokeStage::kDone;
    r.message = "done";
    r.action = PokeAction::kPullIn;
    r.started_s = 1.5;
    r.finished_s = 7.25;
    r.target_Torso = {0.5, -0.05, 0.78};
    r.arm = "right";
    r.features.area_px = 400;
    r.features.box = cv::Rect(10, 20, 30, 40);
    r.features.hu[1] = 0.0123;
    r.features.histogram[5] = 1;
    r.mask = cv::Mat::zeros(240, 320, CV_8UC1);
    r.mask(r.features.box).setTo(255);
    r.contact_rgb = cv::Mat(240, 320, CV_8UC3, cv::Scalar(200, 30, 10));
    return r;
  }
  fs::path dir_;
};

TEST_F(PokeStoreTest, ARecordAndItsImagesRoundTripAcrossReopening) {
  const std::string path = (dir_ / "pokes.sqlite").string();
  {
    PokeStore store(path);
    EXPECT_EQ(store.NextNumber(), 1u);
    store.Save(Done(1));
    EXPECT_GT(store.StoredBytes(1), 0);
  }
  PokeStore store(path);
  const std::optional<PokeRecord> r = store.Get(1);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->stage, PokeStage::kDone);
  EXPECT_EQ(r->action, PokeAction::kPullIn);
  EXPECT_EQ(r->arm, "right");
  EXPECT_DOUBLE_EQ(r->finished_s, 7.25);
  EXPECT_EQ(r->features.box, cv::Rect(10, 20, 30, 40));
  EXPECT_DOUBLE_EQ(r->features.hu[1], 0.0123);
  EXPECT_EQ(r->features.histogram[5], 1.0f);
  ASSERT_EQ(r->mask.type(), CV_8UC1);
  EXPECT_EQ(cv::countNonZero(r->mask), 30 * 40);
  ASSERT_EQ(r->contact_rgb.type(), CV_8UC3);
  EXPECT_EQ(r->contact_rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(200, 30, 10)) << "RGB stays RGB";
  EXPECT_TRUE(r->manipulator_mask.empty()) << "none was stored";
  EXPECT_TRUE(store.Get(1, false)->mask.empty()) << "without images when not asked";
  EXPECT_FALSE(store.Get(2).has_value());
  EXPECT_EQ(store.NextNumber(), 2u) << "numbers go on from the last handed out";
}

TEST_F(PokeStoreTest, NumbersHandedOutAreNotReusedEvenIfNeverStored) {
  const std::string path = (dir_ / "pokes.sqlite").string();
  {
    PokeStore store(path);
    EXPECT_EQ(store.NextNumber(), 1u);
    EXPECT_EQ(store.NextNumber(), 2u);  // in flight when the process died: never saved
  }
  PokeStore store(path);
  EXPECT_EQ(store.NextNumber(), 3u);
  store.Save(Done(3));
  store.Save(Done(5));  // from another store, say
  EXPECT_EQ(store.NextNumber(), 6u);
  const std::vector<PokeRecord> newest_first = store.List(0, 10);
  ASSERT_EQ(newest_first.size(), 2u);
  EXPECT_EQ(newest_first[0].number, 5u);
  EXPECT_EQ(store.List(5, 10).size(), 1u) << "the page below 5";
}

TEST_F(PokeStoreTest, AFileThatIsNotAStoreOrCannotBeWrittenIsNamed) {
  const fs::path junk = dir_ / "junk.sqlite";
  std::ofstream(junk) << "this is not a database, it is a note about one; " << std::string(2000, 'x');
  try {
    PokeStore store(junk.string());
    FAIL() << "a text file was taken for a store";
  } catch (const PokeStoreError& error) {
    EXPECT_NE(std::string(error.what()).find("not a poke store or is corrupt"), std::string::npos) << error.what();
  }
  try {
    PokeStore store((dir_ / "no" / "such" / "dir.sqlite").string());
    FAIL() << "a store in a missing directory was opened";
  } catch (const PokeStoreError& error) {
    EXPECT_NE(std::string(error.what()).find("check that its directory exists"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace gazed
