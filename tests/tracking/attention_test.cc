// Feature maps, their weighted sum, habituation and persistence on synthetic images.
#include "tracking/attention.h"

#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace gazed::tracking {
namespace {

const Eigen::Matrix3d kStill = Eigen::Matrix3d::Identity();

// A dull grey scene with a saturated blue disc and a skin-coloured disc.
cv::Mat Scene(cv::Point blue, cv::Point skin) {
  cv::Mat rgb(240, 320, CV_8UC3, cv::Scalar(110, 110, 105));
  cv::circle(rgb, blue, 12, cv::Scalar(25, 100, 230), cv::FILLED);
  cv::circle(rgb, skin, 12, cv::Scalar(215, 170, 145), cv::FILLED);
  return rgb;
}

Attention::Options Options() {
  Attention::Options options;
  options.persistence = 0.5;
  return options;
}

TEST(FeatureMapsTest, ColourAndSkinRespondWhereTheyShould) {
  const cv::Mat rgb = Scene({80, 120}, {240, 120});
  const cv::Mat colour = ColourMap(rgb), skin = SkinToneMap(rgb);
  EXPECT_GT(colour.at<float>(120, 80), 0.7f);
  EXPECT_LT(colour.at<float>(20, 20), 0.1f);
  EXPECT_EQ(skin.at<float>(120, 240), 1.f);
  EXPECT_EQ(skin.at<float>(120, 80), 0.f);
  EXPECT_EQ(skin.at<float>(20, 20), 0.f);
}

TEST(FeatureMapsTest, MotionIgnoresTheShiftTheEyesCaused) {
  MotionMap motion;
  const cv::Mat before = Scene({80, 120}, {240, 120});
  cv::Mat shifted;
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 7, 0, 1, -3);
  cv::warpAffine(before, shifted, shift, before.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  Eigen::Matrix3d eyes_moved = Eigen::Matrix3d::Identity();
  eyes_moved(0, 2) = 7;
  eyes_moved(1, 2) = -3;
  motion.Update(before, kStill);
  EXPECT_EQ(cv::countNonZero(motion.Update(shifted, eyes_moved)), 0) << "own motion predicted";
  motion.Update(before, kStill);
  EXPECT_GT(cv::countNonZero(motion.Update(shifted, kStill)), 50) << "unpredicted motion shows";
}

TEST(FeatureMapsTest, TheFaceDetectorLoadsAndAMissingCascadeIsNamed) {
  FaceDetector faces;
  EXPECT_TRUE(faces.Detect(Scene({80, 120}, {240, 120})).empty());
  try {
    FaceDetector missing("/nonexistent/cascade.xml");
    FAIL() << "no exception";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()),
              "cannot load the face cascade '/nonexistent/cascade.xml' (Debian: apt-get install opencv-data)");
  }
}

TEST(FeatureMapsTest, TheFaceDetectorFindsAFrontalFace) {
  // Public-domain portrait from Debian's python-matplotlib-data.
  const cv::Mat bgr = cv::imread("/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg");
  ASSERT_FALSE(bgr.empty()) << "grace_hopper.jpg missing: install python-matplotlib-data (scripts/install-deps.sh does)";
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  cv::resize(rgb, rgb, cv::Size(320, 320 * rgb.rows / rgb.cols));  // eye-image scale
  FaceDetector faces;
  const std::vector<cv::Rect> found = faces.Detect(rgb);
  ASSERT_EQ(found.size(), 1u);
  // The face is in the upper middle of the portrait; the map marks it.
  EXPECT_NEAR(found[0].x + found[0].width / 2.0, rgb.cols / 2.0, rgb.cols / 6.0);
  EXPECT_EQ(FaceDetector::Map(found, rgb.size()).at<float>(found[0].y + found[0].height / 2, found[0].x + found[0].width / 2), 1.f);
}

TEST(AttentionTest, WeightsChooseTheWinner) {
  Attention attention(Options());
  const cv::Mat rgb = Scene({80, 120}, {240, 120});
  const Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  AttentionWeights colour_only;
  colour_only.skin = colour_only.motion = colour_only.face = colour_only.habituation = 0;
  attention.set_weights(colour_only);
  EXPECT_LT(cv::norm(attention.Update(rgb, kStill, X, 0.03).peak - cv::Point2d(80, 120)), 4);
  AttentionWeights skin_heavy = colour_only;
  skin_heavy.colour = 0.2f;
  skin_heavy.skin = 2;
  attention.set_weights(skin_heavy);
  EXPECT_LT(cv::norm(attention.Update(rgb, kStill, X, 0.03).peak - cv::Point2d(240, 120)), 4);
}

TEST(AttentionTest, PersistenceHoldsTheLocusAgainstASlightlyBetterRival) {
  Attention::Options options = Options();
  options.persistence = 0.5;
  Attention attention(options);
  AttentionWeights weights;
  weights.skin = weights.motion = weights.face = weights.habituation = 0;
  attention.set_weights(weights);
  const Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  cv::Mat rgb(240, 320, CV_8UC3, cv::Scalar(110, 110, 105));
  cv::circle(rgb, {80, 120}, 12, cv::Scalar(25, 100, 230), cv::FILLED);
  ASSERT_TRUE(attention.Update(rgb, kStill, X, 0.03).switched);
  cv::circle(rgb, {240, 120}, 14, cv::Scalar(20, 80, 250), cv::FILLED);  // a little more salient
  AttentionResult held = attention.Update(rgb, kStill, X, 0.03);
  EXPECT_GT(held.peak_salience, held.locus_salience);
  EXPECT_FALSE(held.switched);
  EXPECT_LT(cv::norm(held.locus - cv::Point2d(80, 120)), 4);
  attention.set_persistence(0);  // no persistence: a slave to fluctuations
  EXPECT_TRUE(attention.Update(rgb, kStill, X, 0.03).switched);
}

TEST(AttentionTest, HabituationMakesTheRobotLookAway) {
  Attention attention(Options());
  AttentionWeights weights;
  weights.skin = weights.motion = weights.face = 0;
  attention.set_weights(weights);
  // The eye looks straight at the blue disc at the image centre; a dimmer disc is aside.
  cv::Mat rgb(240, 320, CV_8UC3, cv::Scalar(110, 110, 105));
  cv::circle(rgb, {160, 120}, 12, cv::Scalar(25, 100, 230), cv::FILLED);
  cv::circle(rgb, {40, 120}, 12, cv::Scalar(60, 100, 170), cv::FILLED);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // optical frame looking along torso x
  EXPECT_LT(cv::norm(attention.Update(rgb, kStill, X, 0.03).locus - cv::Point2d(160, 120)), 4);
  bool looked_away = false;
  for (int frame = 0; frame < 200 && !looked_away; ++frame) {
    looked_away = cv::norm(attention.Update(rgb, kStill, X, 1.0 / 30).locus - cv::Point2d(40, 120)) < 6;
  }
  EXPECT_TRUE(looked_away) << "habituation never let the dimmer disc win";
  EXPECT_GT(attention.habituation().Level({0, 0}), 0.3);
}


TEST(AttentionTest, OptionsNameEachFieldOutOfRange) {
  Attention::Options options;
  EXPECT_TRUE(options.IsValid(nullptr));
  options.camera.width = 0;
  options.persistence = -1;
  options.surround_px = 60;
  options.habituation.radius_rad = 2;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "camera.width 0 is not > 0; persistence -1 is not >= 0; surround_px 60 is not odd and >= 1; "
                   "habituation.radius_rad 2 is not in (0, pi/2)");
  EXPECT_THROW(Attention{options}, std::invalid_argument);
  EXPECT_THROW(Habituation{options.habituation}, std::invalid_argument);
}

}  // namespace
}  // namespace gazed::tracking
