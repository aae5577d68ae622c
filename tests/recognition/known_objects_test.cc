// What the service keeps of the object memory: views re-entered with their ids through a
// new filter, ids never given twice, the object seen at a pixel, and figure 5-11's prototype.
#include "recognition/known_objects.h"
#include "recognition/object_prototype.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "tests/recognition/synthetic_views.h"

namespace gazed::recognition {
namespace {

using testing::kCube;
using testing::kTile;
using testing::PokedView;

TEST(KnownObjectsTest, RestoredViewsKeepTheirIdsAndForgottenIdsAreNotGivenAgain) {
  const OrientationCatalog catalog = testing::TaughtCatalog(300);
  KnownObjects known(catalog);
  const testing::ColourView cube = PokedView(kCube, {160, 120}, 10, 1.0, 1);
  known.enrolment().Restore(5, cube.rgb, cube.mask);  // enrolled as object 5 in an earlier run
  known.enrolment().Reserve(7);                       // 6 was forgotten
  EXPECT_EQ(known.enrolment().objects(), 7);
  const testing::ColourView tile = PokedView(kTile, {150, 110}, 30, 1.1, 2);
  EXPECT_EQ(known.enrolment().Enrol(tile.rgb, tile.mask), 7) << "a new thing, after the forgotten one";
  const testing::ColourView cube_again = PokedView(kCube, {170, 125}, 50, 0.9, 3);
  EXPECT_EQ(known.enrolment().Enrol(cube_again.rgb, cube_again.mask), 5) << "the restored cube, turned";
  EXPECT_THROW(known.enrolment().Restore(-1, cube.rgb, cube.mask), std::invalid_argument);

  cv::Mat scene = testing::Mondrian(11);
  testing::DrawNested(scene, nullptr, kCube, {215, 95}, 40, 1.2);
  scene = testing::Noisy(scene, 5);
  const std::vector<Detection> found = known.Recognise(scene);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front().object, 5);
  const std::optional<Detection> at = KnownObjects::At(found, {215, 95});
  ASSERT_TRUE(at.has_value()) << "the cube's centre is on its segmentation";
  EXPECT_EQ(at->object, 5);
  EXPECT_FALSE(KnownObjects::At(found, {5, 235}).has_value()) << "a corner of the table";

  known.enrolment().Forget(5);
  for (const Detection& d : known.Recognise(scene)) EXPECT_NE(d.object, 5) << "forgotten";
}

// Thesis 5.7: several known objects in one image, each found where it is, each pixel of
// theirs named for the right one.
TEST(KnownObjectsTest, TwoKnownObjectsInOneFrameAreEachFoundWhereTheyAre) {
  const OrientationCatalog catalog = testing::TaughtCatalog(300);
  KnownObjects known(catalog);
  const testing::ColourView cube = PokedView(kCube, {160, 120}, 10, 1.0, 1);
  const testing::ColourView tile = PokedView(kTile, {150, 110}, 30, 1.1, 2);
  ASSERT_EQ(known.enrolment().Enrol(cube.rgb, cube.mask), 0);
  ASSERT_EQ(known.enrolment().Enrol(tile.rgb, tile.mask), 1);
  cv::Mat scene = testing::Mondrian(13);
  const cv::Point2f cube_at(90, 160), tile_at(235, 85);
  testing::DrawNested(scene, nullptr, kCube, cube_at, -20, 1.1);
  testing::DrawNested(scene, nullptr, kTile, tile_at, 55, 0.9);
  scene = testing::Noisy(scene, 5);
  const std::vector<Detection> found = known.Recognise(scene);
  for (const auto& [object, at] : {std::pair<int, cv::Point2f>{0, cube_at}, {1, tile_at}}) {
    const auto seen = std::find_if(found.begin(), found.end(), [&](const Detection& d) { return d.object == object; });
    ASSERT_NE(seen, found.end()) << "object " << object << " in the frame";
    EXPECT_LT(cv::norm(seen->centre - at), 8) << "object " << object << " at " << seen->centre;
    const std::optional<Detection> here = KnownObjects::At(found, cv::Point(at));
    ASSERT_TRUE(here.has_value()) << "object " << object;
    EXPECT_EQ(here->object, object);
  }
}

// A fixation on one object that stands beside a better-recognised one is on the one under it.
TEST(KnownObjectsTest, TheObjectAtAPixelIsTheOneWhoseMaskIsNearest) {
  const auto Seen = [](int object, const cv::Rect& where) {
    Detection d;
    d.object = object;
    d.mask = cv::Mat::zeros(240, 320, CV_8UC1);
    cv::rectangle(d.mask, where, cv::Scalar(255), cv::FILLED);
    return d;
  };
  const std::vector<Detection> found = {Seen(1, {100, 100, 40, 40}), Seen(2, {141, 100, 40, 40})};  // best first
  const auto ObjectAt = [&](cv::Point px) {
    const std::optional<Detection> at = KnownObjects::At(found, px);
    return at ? at->object : -1;
  };
  EXPECT_EQ(ObjectAt({143, 120}), 2) << "inside the second, 4 px from the first";
  EXPECT_EQ(ObjectAt({139, 120}), 1) << "on the first's last column";
  EXPECT_EQ(ObjectAt({140, 120}), 1) << "between them, as near both: the better detection";
  EXPECT_EQ(ObjectAt({184, 120}), 2) << "4 px past the second's edge";
  EXPECT_EQ(ObjectAt({185, 120}), -1) << "5 px past it";
}

// Thesis 5.9: views turned, flipped and scaled come into line; the one that is not the
// object's (a bad segmentation that took in the table) is not its prototype.
TEST(ObjectPrototypeTest, ViewsAreAlignedAndTheViewNearestTheirAverageIsThePrototype) {
  // An L of two colours: asymmetric, so only the right flips bring the views into line.
  const auto View = [](double angle_deg, double scale, bool mirrored) {
    cv::Mat rgb(240, 320, CV_8UC3, testing::kTable), mask = cv::Mat::zeros(240, 320, CV_8UC1);
    cv::Mat shape = cv::Mat::zeros(240, 320, CV_8UC1);
    cv::rectangle(shape, cv::Rect(130, 110, 60, 16), cv::Scalar(255), cv::FILLED);
    cv::rectangle(shape, cv::Rect(mirrored ? 174 : 130, 90, 16, 20), cv::Scalar(128), cv::FILLED);
    const cv::Mat turn = cv::getRotationMatrix2D({160, 118}, angle_deg, scale);
    cv::warpAffine(shape, shape, turn, shape.size(), cv::INTER_NEAREST);
    rgb.setTo(testing::kRed, shape == 255);
    rgb.setTo(testing::kGreen, shape == 128);
    mask.setTo(255, shape > 0);
    return std::make_pair(rgb, mask);
  };
  std::vector<cv::Mat> rgb, masks;
  for (int i = 0; i < 6; ++i) {
    auto [image, mask] = View(35.0 * i, 0.8 + 0.08 * i, i % 2 == 1);
    rgb.push_back(image);
    masks.push_back(mask);
  }
  cv::Mat bad = rgb[0].clone(), bad_mask = cv::Mat::zeros(240, 320, CV_8UC1);
  cv::rectangle(bad_mask, cv::Rect(100, 60, 130, 110), cv::Scalar(255), cv::FILLED);
  rgb.push_back(bad);
  masks.push_back(bad_mask);

  const Prototype p = PrototypeOf(rgb, masks);
  ASSERT_EQ(p.average_rgb.size(), cv::Size(96, 96));
  EXPECT_LT(p.best, 6u) << "the bad segmentation is not the prototype";
  cv::Mat agreed;
  cv::threshold(p.average_mask, agreed, 0.75 * 255, 255, cv::THRESH_BINARY);
  // Each aligned view fills a quarter of the canvas: three quarters of them agree on most of it.
  EXPECT_GT(cv::countNonZero(agreed), 0.6 * 0.25 * 96 * 96);
  EXPECT_THROW(PrototypeOf({}, {}), std::invalid_argument);
  EXPECT_THROW(PrototypeOf({rgb[0]}, {cv::Mat::zeros(240, 320, CV_8UC1)}), std::invalid_argument) << "an empty mask";
}

}  // namespace
}  // namespace gazed::recognition
