// catalog-eval's reader of poke-eval's views: order, labels, and clear errors.
#include "clients/poke_views/view_set.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

namespace gazed::poke_views {
namespace {

class ViewSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("view_set_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void Write(const std::string& stem, cv::Size size = {32, 24}, bool with_mask = true) {
    cv::imwrite((dir_ / (stem + "_rgb.png")).string(), cv::Mat(size, CV_8UC3, cv::Scalar(10, 20, 30)));
    if (with_mask) cv::imwrite((dir_ / (stem + "_mask.png")).string(), cv::Mat(size, CV_8UC1, cv::Scalar(255)));
  }
  std::string Refusal() {
    try {
      ReadViews(dir_.string());
    } catch (const std::runtime_error& error) {
      return error.what();
    }
    return "read";
  }
  std::filesystem::path dir_;
};

TEST_F(ViewSetTest, ViewsAreReadInSeedOrderWithTheirLabels) {
  Write("plain_12_cube");
  Write("clutter_3_toy_car");
  Write("plain_3_ball");
  std::ofstream(dir_ / "pokes.csv") << "not a view\n";
  const std::vector<View> views = ReadViews(dir_.string());
  ASSERT_EQ(views.size(), 3u);
  EXPECT_EQ(views[0].scene, "clutter");
  EXPECT_EQ(views[0].object, "toy_car") << "an object's name may hold underscores";
  EXPECT_EQ(views[1].object, "ball");
  EXPECT_EQ(views[2].seed, 12u);
  EXPECT_EQ(views[2].rgb.at<cv::Vec3b>(0, 0), cv::Vec3b(30, 20, 10)) << "RGB, not OpenCV's BGR";
  EXPECT_EQ(views[2].mask.type(), CV_8UC1);
}

TEST_F(ViewSetTest, EveryOtherViewOfEachObjectTeaches) {
  for (const char* stem : {"plain_0_cube", "plain_1_car", "plain_2_cube", "plain_3_car", "plain_4_cube", "plain_5_car"}) Write(stem);
  const std::vector<View> views = ReadViews(dir_.string());
  const ViewSplit split = SplitViews(views);
  ASSERT_EQ(split.taught.size(), 4u);
  ASSERT_EQ(split.held_out.size(), 2u);
  EXPECT_EQ(split.taught[0]->seed, 0u);
  EXPECT_EQ(split.taught[1]->seed, 1u) << "the car's first view teaches too";
  EXPECT_EQ(split.held_out[0]->seed, 2u);
  EXPECT_EQ(split.held_out[1]->seed, 3u);
}

TEST_F(ViewSetTest, AMissingMaskAMisnamedFileOrAnEmptyDirectoryIsNamed) {
  EXPECT_NE(Refusal().find("no views"), std::string::npos) << Refusal();
  Write("plain_1_cube", {32, 24}, false);
  EXPECT_NE(Refusal().find("plain_1_cube_mask.png"), std::string::npos) << Refusal();
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
  for (const std::string stem : {"oops", "plain_x_cube"}) {
    Write(stem);
    EXPECT_NE(Refusal().find("is not named SCENE_SEED_OBJECT"), std::string::npos) << Refusal();
    std::filesystem::remove(dir_ / (stem + "_rgb.png"));
  }
  EXPECT_THROW(ReadViews((dir_ / "nowhere").string()), std::runtime_error);
}

}  // namespace
}  // namespace gazed::poke_views
