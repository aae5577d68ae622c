#include "recognition/pair_hash.h"
#include "recognition/object_enrolment.h"
#include "recognition/object_recogniser.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "recognition/view_regions.h"
#include "tests/recognition/synthetic_views.h"

namespace gazed::recognition {
namespace {

using testing::DrawNested;
using testing::kCube;
using testing::kTile;
using testing::Mondrian;
using testing::Noisy;
using testing::kTable;
using testing::kYellow;

class PairHashTest : public ::testing::Test {
 protected:
  PairHashTest() : filter_(testing::TaughtCatalog(300)) {}
  // A training view of `sides` alone on the table, as a poke would give it.
  void Teach(int object, const std::vector<std::pair<double, cv::Scalar>>& sides) {
    cv::Mat rgb(240, 320, CV_8UC3, kTable), mask = cv::Mat::zeros(240, 320, CV_8UC1);
    DrawNested(rgb, &mask, sides, {160, 120}, 10, 1.0);
    rgb = Noisy(rgb, 3);
    ASSERT_GT(hash_.AddView(object, RegionsOf(rgb, filter_), rgb, mask), 20);
  }
  OrientationFilter filter_;
  PairHash hash_;
};

// Figures 5-3 and 5-4: the poked object is found in a Mondrian with a distractor that is
// its outer square alone, turned and at another scale; its regions segment it.
TEST_F(PairHashTest, APokedObjectIsFoundTurnedAndScaledAmongDistractors) {
  Teach(0, kCube);
  cv::Mat scene = Mondrian(11), truth = cv::Mat::zeros(240, 320, CV_8UC1);
  DrawNested(scene, nullptr, {{50, kYellow}}, {70, 170}, 0, 1.0);  // the yellow square, empty
  DrawNested(scene, &truth, kCube, {215, 95}, 40, 1.3);
  scene = Noisy(scene, 5);
  const std::vector<Detection> found = hash_.Match(RegionsOf(scene, filter_), scene);
  ASSERT_FALSE(found.empty());
  const Detection& d = found.front();
  EXPECT_EQ(d.object, 0);
  EXPECT_LT(cv::norm(d.centre - cv::Point2f(215, 95)), 6);
  EXPECT_NEAR(d.scale, 1.3, 0.2);
  const double overlap = cv::countNonZero(d.mask & truth) / static_cast<double>(cv::countNonZero(truth));
  const double spill = cv::countNonZero(d.mask & ~truth) / static_cast<double>(cv::countNonZero(d.mask));
  EXPECT_GT(overlap, 0.6);
  EXPECT_LT(spill, 0.3);
}

// Each object's votes can peak in more than one place: each peak is proposed, the weaker
// too, so a stronger chance agreement does not hide the object.
TEST_F(PairHashTest, EveryPeakOfAnObjectsVotesIsProposed) {
  cv::Mat scene(240, 320, CV_8UC3, kTable);
  DrawNested(scene, nullptr, kCube, {80, 120}, 20, 1.0);
  DrawNested(scene, nullptr, kCube, {230, 110}, -15, 0.8);
  scene = Noisy(scene, 9);
  const OrientedRegions regions = RegionsOf(scene, filter_);
  const auto proposed = [&](const PairHash& hash) {
    const std::vector<Detection> found = hash.Match(regions, scene);
    const auto near = [&](cv::Point2f at) {
      return std::any_of(found.begin(), found.end(), [&](const Detection& d) { return d.object == 0 && cv::norm(d.centre - at) < 8; });
    };
    return std::make_pair(near({80, 120}), near({230, 110}));
  };
  PairHashOptions one;
  one.proposals_per_object = 1;
  PairHash single(one);
  cv::Mat rgb(240, 320, CV_8UC3, kTable), mask = cv::Mat::zeros(240, 320, CV_8UC1);
  DrawNested(rgb, &mask, kCube, {160, 120}, 10, 1.0);
  rgb = Noisy(rgb, 3);
  const OrientedRegions taught = RegionsOf(rgb, filter_);
  single.AddView(0, taught, rgb, mask);
  hash_.AddView(0, taught, rgb, mask);
  EXPECT_EQ(proposed(hash_), std::make_pair(true, true));
  EXPECT_EQ(single.Match(regions, scene).size(), 1u) << "one proposal an object when asked for one";
  one.proposals_per_object = 0;
  EXPECT_THROW(PairHash{one}, std::invalid_argument);
}

TEST_F(PairHashTest, TwoKnownObjectsAreToldApartAndAForgottenOneIsNotFound) {
  Teach(0, kCube);
  Teach(1, kTile);
  cv::Mat scene = Mondrian(12);
  DrawNested(scene, nullptr, kTile, {100, 140}, -25, 0.9);
  scene = Noisy(scene, 6);
  const OrientedRegions regions = RegionsOf(scene, filter_);
  std::vector<Detection> found = hash_.Match(regions, scene);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front().object, 1);
  EXPECT_LT(cv::norm(found.front().centre - cv::Point2f(100, 140)), 6);
  const size_t before = hash_.entries();
  hash_.Forget(1);
  EXPECT_LT(hash_.entries(), before);
  found = hash_.Match(regions, scene);
  EXPECT_TRUE(found.empty() || found.front().object == 0);
  if (!found.empty()) {
    EXPECT_GT(cv::norm(found.front().centre - cv::Point2f(100, 140)), 20) << "the cube is not there";
  }
  EXPECT_THROW(hash_.AddView(-1, regions, scene, cv::Mat::zeros(240, 320, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(hash_.Match(regions, cv::Mat(120, 160, CV_8UC3)), std::invalid_argument);
}

// Orange lies on the boundary between the keys' red and yellow: a little shading tips its
// hue either way. An orange object taught at one hue keeps its votes at the other side.
TEST_F(PairHashTest, AnOrangeObjectIsFoundWhenShadingTipsItsHueAcrossAColourBoundary) {
  const cv::Scalar lit(230, 140, 30), shaded(230, 120, 30);  // hue 33 and 27 degrees
  Teach(0, {{64, lit}, {26, testing::kPurple}});
  const auto votes = [&](const cv::Scalar& orange) {
    cv::Mat scene = Mondrian(11);
    DrawNested(scene, nullptr, {{64, orange}, {26, testing::kPurple}}, {200, 110}, 25, 1.1);
    scene = Noisy(scene, 5);
    const std::vector<Detection> found = hash_.Match(RegionsOf(scene, filter_), scene);
    EXPECT_FALSE(found.empty());
    if (found.empty()) return 0.0;
    EXPECT_EQ(found.front().object, 0);
    EXPECT_LT(cv::norm(found.front().centre - cv::Point2f(200, 110)), 6);
    return found.front().votes;
  };
  const double same = votes(lit);
  EXPECT_GT(votes(shaded), 0.7 * same) << "taught at 33 degrees, seen at 27";
}

// The recogniser confirms pair hashing's proposal by the colours inside it: the cube's
// proposal keeps most of its votes; a forgotten object is not proposed at all.
TEST_F(PairHashTest, TheRecogniserConfirmsAProposalByItsColours) {
  ObjectRecogniser recogniser(filter_);
  cv::Mat view(240, 320, CV_8UC3, kTable), mask = cv::Mat::zeros(240, 320, CV_8UC1);
  DrawNested(view, &mask, kCube, {160, 120}, 10, 1.0);
  view = Noisy(view, 3);
  ASSERT_GT(recogniser.AddView(4, view, mask), 20);
  cv::Mat scene = Mondrian(11);
  DrawNested(scene, nullptr, kCube, {215, 95}, 40, 1.3);
  scene = Noisy(scene, 5);
  const OrientedRegions regions = RegionsOf(scene, filter_);
  const std::vector<Detection> proposed = recogniser.hash().Match(regions, scene);
  const std::vector<Detection> confirmed = recogniser.Recognise(regions, scene);
  ASSERT_FALSE(confirmed.empty());
  ASSERT_FALSE(proposed.empty());
  EXPECT_EQ(confirmed.front().object, 4);
  EXPECT_LE(confirmed.front().votes, proposed.front().votes);
  EXPECT_GT(confirmed.front().votes, 0.5 * proposed.front().votes) << "its colours are the cube's";
  recogniser.Forget(4);
  EXPECT_TRUE(recogniser.Recognise(scene).empty());
  EXPECT_THROW(recogniser.AddView(1, view, cv::Mat::zeros(240, 320, CV_8UC1)), std::invalid_argument) << "an empty mask";
}

// A poke that moved two things gives a view of both. Where the other one is seen, the
// view's proposal lies on that object's own stronger one and is explained away by it.
TEST_F(PairHashTest, AViewThatTookInAnotherObjectIsExplainedAwayWhereThatObjectIs) {
  ObjectRecogniser recogniser(filter_);
  const testing::ColourView cube = testing::PokedView(kCube, {160, 120}, 10, 1.0, 3);
  ASSERT_GT(recogniser.AddView(0, cube.rgb, cube.mask), 20);
  testing::ColourView both = testing::PokedView(kCube, {110, 120}, 10, 1.0, 4);  // the cube, and a tile beside it
  DrawNested(both.rgb, &both.mask, kTile, {190, 120}, 0, 1.0);
  cv::rectangle(both.mask, cv::Rect(110, 90, 80, 60), cv::Scalar(255), cv::FILLED);  // the motion between them
  ASSERT_GT(recogniser.AddView(1, both.rgb, both.mask), 20);
  cv::Mat scene = Mondrian(12), truth = cv::Mat::zeros(240, 320, CV_8UC1);
  DrawNested(scene, &truth, kCube, {200, 100}, 30, 1.1);
  scene = Noisy(scene, 6);
  const auto on_cube = [&](const Detection& d) {
    return d.object == 1 && cv::countNonZero(d.mask & truth) > 0.5 * cv::countNonZero(d.mask);
  };
  const OrientedRegions regions = RegionsOf(scene, filter_);
  const std::vector<Detection> proposed = recogniser.hash().Match(regions, scene);
  ASSERT_TRUE(std::any_of(proposed.begin(), proposed.end(), on_cube)) << "the view of both is proposed on the cube";
  const std::vector<Detection> found = recogniser.Recognise(regions, scene);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front().object, 0);
  EXPECT_LT(cv::norm(found.front().centre - cv::Point2f(200, 100)), 6);
  EXPECT_TRUE(std::none_of(found.begin(), found.end(), on_cube)) << "explained away by the cube";
}

// Thesis 5.8: views poked one after another, with no labels, form one object per thing.
TEST_F(PairHashTest, EnrolmentFormsOneObjectForEachThingPoked) {
  ObjectEnrolment enrolment(filter_);
  std::vector<int> ids;
  for (int view = 0; view < 6; ++view) {
    cv::Mat rgb(240, 320, CV_8UC3, kTable), mask = cv::Mat::zeros(240, 320, CV_8UC1);
    DrawNested(rgb, &mask, view % 2 ? kTile : kCube, {150.0f + 5 * view, 120}, 20.0 * view, 1.0 + 0.05 * view);
    ids.push_back(enrolment.Enrol(Noisy(rgb, static_cast<unsigned>(view)), mask));
  }
  EXPECT_EQ(enrolment.objects(), 2);
  EXPECT_EQ(ids, (std::vector<int>{0, 1, 0, 1, 0, 1}));
  EnrolmentOptions bad;
  bad.min_colour_alone = 0;
  EXPECT_THROW(ObjectEnrolment(filter_, bad), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::recognition
