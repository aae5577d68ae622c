// The BU dataset layout: .dat rows, their sign convention, and listing a directory.
#include "headpose/bu_dataset.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace gazed::headpose {
namespace {

class BuDatasetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("bu_dataset_test_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;
};

TEST_F(BuDatasetTest, WrittenTruthReadsBackOneRowPerFrame) {
  std::vector<BuPoseRow> rows;
  for (int i = 0; i < 5; ++i) rows.push_back({i + 1.0, {0.01 * i, -0.02, 0.75}, {10.0 * i, -3.0 * i, 1.5 * i}});
  const std::string path = (dir_ / "jam1.dat").string();
  WriteBuTruth(path, rows);
  const std::vector<BuPoseRow> back = ReadBuTruth(path, 5);  // the file has 6 rows
  ASSERT_EQ(back.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(back[i].angles.yaw, rows[i].angles.yaw, 1e-3);
    EXPECT_NEAR(back[i].angles.pitch, rows[i].angles.pitch, 1e-3);
    EXPECT_NEAR(back[i].angles.roll, rows[i].angles.roll, 1e-3);
    EXPECT_NEAR(back[i].position.x(), rows[i].position.x(), 1e-3);
  }
  EXPECT_EQ(ReadBuTruth(path).size(), 6u) << "without a frame count every row is returned";
}

TEST_F(BuDatasetTest, ColumnsAreRollYawPitchWithBuSigns) {
  // Columns 5, 6, 7 are roll, yaw, pitch; BU's yaw and roll are the negatives of ours.
  const std::string path = Write("a.dat", "1 0 0 0 5 -20 7\n");
  const BuPoseRow row = ReadBuTruth(path, 1).at(0);
  EXPECT_DOUBLE_EQ(row.angles.roll, -5);
  EXPECT_DOUBLE_EQ(row.angles.yaw, 20);
  EXPECT_DOUBLE_EQ(row.angles.pitch, 7);
}

TEST_F(BuDatasetTest, MalformedTruthNamesTheLine) {
  const std::string path = Write("bad.dat", "1 0 0 0 1 2 3\n2 0 0 0 1 nan 3\n");
  try {
    ReadBuTruth(path);
    FAIL() << "accepted a NaN";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.dat:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadBuTruth(Write("short.dat", "1 2 3\n")), std::runtime_error);
  EXPECT_THROW(ReadBuTruth(Write("three.dat", "1 0 0 0 1 2 3\n2 0 0 0 1 2 3\n3 0 0 0 1 2 3\n"), 5), std::runtime_error)
      << "3 rows fit neither 5 nor 6";
  EXPECT_THROW(ReadBuTruth((dir_ / "missing.dat").string()), std::runtime_error);
}

TEST_F(BuDatasetTest, ListsVideosThatHaveTruthSortedByName) {
  Write("jim1.avi", "");
  Write("jim1.dat", "");
  Write("jam1.avi", "");
  Write("jam1.dat", "");
  Write("llm1.avi", "");  // no truth: not a sequence
  const std::vector<BuSequence> sequences = ListBuSequences(dir_.string());
  ASSERT_EQ(sequences.size(), 2u);
  EXPECT_EQ(sequences[0].name, "jam1");
  EXPECT_EQ(sequences[1].name, "jim1");
  EXPECT_THROW(ListBuSequences((dir_ / "nothing").string()), std::runtime_error);
  std::filesystem::create_directories(dir_ / "empty");
  EXPECT_THROW(ListBuSequences((dir_ / "empty").string()), std::runtime_error);
}

TEST(BuNamesTest, FortyFiveSequencesOfFiveSubjects) {
  const std::vector<std::string> names = BuSequenceNames();
  ASSERT_EQ(names.size(), 45u);
  EXPECT_EQ(names.front(), "jam1");
  EXPECT_EQ(names[9], "jim1");
  EXPECT_EQ(names.back(), "vam9");
}

}  // namespace
}  // namespace gazed::headpose
