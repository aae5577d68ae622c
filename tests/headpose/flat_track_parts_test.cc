// Unit tests of the flat-track pieces on synthetic images.

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/units.h"
#include "headpose/camera_motion.h"
#include "headpose/ellipsoid_pose.h"
#include "headpose/eye_paths.h"
#include "headpose/face_cascade.h"
#include "headpose/flat_track.h"
#include "headpose/frontal_detector.h"
#include "headpose/head_outline.h"
#include "headpose/orientation_hold.h"
#include "headpose/parallel_region.h"
#include "headpose/skin_model.h"
#include "headpose/tracker_mesh.h"
#include "headpose/two_layer_model.h"
#include "tests/headpose/synthetic_images.h"

namespace gazed::headpose {
namespace {

using testing::FaceSprite;
using testing::Texture;

double IoU(const cv::Mat& a, const cv::Mat& b) {
  return static_cast<double>(cv::countNonZero(a & b)) / std::max(1, cv::countNonZero(a | b));
}

TEST(TwoLayerModelTest, SeparatesMovingTexturedDiscFromStaticTexturedBackground) {
  const cv::Mat background = Texture({320, 240}, 40, 220, 1.5, 1);
  const cv::Mat disc_texture = Texture({320, 240}, 40, 220, 1.5, 2);
  TwoLayerModel model(TwoLayerOptions{});
  cv::Mat truth;
  for (int f = 0; f < 14; ++f) {
    const cv::Point centre(100 + 3 * f, 120);
    // The disc's texture moves with it.
    cv::Mat shifted;
    cv::warpAffine(disc_texture, shifted, cv::Mat((cv::Mat_<double>(2, 3) << 1, 0, 3 * f, 0, 1, 0)), background.size(),
                   cv::INTER_NEAREST, cv::BORDER_REFLECT);
    truth = cv::Mat::zeros(background.size(), CV_8UC1);
    cv::circle(truth, centre, 35, cv::Scalar(255), cv::FILLED);
    cv::Mat frame = background.clone();
    shifted.copyTo(frame, truth);
    model.Update(frame);
  }
  ASSERT_TRUE(model.has_body());
  EXPECT_EQ(model.body_motion(), cv::Point(3, 0));
  EXPECT_GT(IoU(model.body_mask(), truth), 0.8);
}

TEST(TwoLayerModelTest, NoBodyWithoutMotion) {
  const cv::Mat background = Texture({160, 120}, 40, 220, 1.5, 3);
  TwoLayerModel model(TwoLayerOptions{});
  for (int f = 0; f < 5; ++f) model.Update(background);
  EXPECT_FALSE(model.has_body());
  EXPECT_EQ(cv::countNonZero(model.body_mask()), 0);
}

TEST(CameraMotionTest, AMotionCarriesPointsAndAStillCameraMovesNone) {
  const CameraMotion shift(1, 0, -35, 0, 1, 2, 0, 0, 1);
  const cv::Point2f moved = Moved(shift, cv::Point2f(159.5f, 119.5f));
  EXPECT_NEAR(moved.x, 124.5, 1e-3);
  EXPECT_NEAR(moved.y, 121.5, 1e-3);
  EXPECT_FALSE(IsStill(shift, {320, 240}));
  EXPECT_TRUE(IsStill(StillCamera(), {320, 240}));
}

TEST(CameraMotionTest, WhatTheTurnBroughtIntoViewTakesTheNewFramesPixels) {
  const cv::Mat before(40, 60, CV_8UC1, cv::Scalar(10)), now(40, 60, CV_8UC1, cv::Scalar(200));
  const cv::Mat warped = WarpOnto(before, now, CameraMotion(1, 0, 5, 0, 1, 0, 0, 0, 1));  // the view moved 5 px right
  EXPECT_EQ(warped.at<uchar>(20, 2), 200) << "nothing of the previous frame lands left of x = 5";
  EXPECT_EQ(warped.at<uchar>(20, 30), 10);
  EXPECT_THROW(WarpOnto(before, cv::Mat(40, 61, CV_8UC1), StillCamera()), std::invalid_argument);
}

// The background slides by 6 px a frame, as when the eye pans: told the turn, the two-layer
// model finds nothing moving; not told, the whole view is its body.
TEST(TwoLayerModelTest, TheCamerasOwnTurnIsNoBody) {
  const cv::Mat world = Texture({400, 240}, 40, 220, 1.5, 4);
  for (const bool told : {false, true}) {
    TwoLayerModel model(TwoLayerOptions{});
    for (int f = 0; f < 6; ++f) {
      model.Update(world(cv::Rect(6 * f, 0, 320, 240)), told && f > 0 ? CameraMotion(1, 0, -6, 0, 1, 0, 0, 0, 1)
                                                                        : StillCamera());
    }
    EXPECT_EQ(model.has_body(), !told) << (told ? "told" : "not told");
  }
}

cv::Mat BodyMask(const cv::RotatedRect& head) {
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  cv::ellipse(mask, head, cv::Scalar(255), cv::FILLED);
  const int x = static_cast<int>(head.center.x), y = static_cast<int>(head.center.y);
  cv::rectangle(mask, cv::Rect(x - 10, y + 30, 20, 25), cv::Scalar(255), cv::FILLED);  // neck
  cv::rectangle(mask, cv::Rect(x - 70, y + 50, 140, 100), cv::Scalar(255), cv::FILLED);  // shoulders
  return mask;
}

TEST(HeadOutlineTest, EllipseFitRecoversTheDrawnHead) {
  for (const float tilt : {0.f, 15.f, -12.f}) {
    const cv::RotatedRect head({160, 80}, {56, 72}, tilt);
    const HeadOutline o = FindHeadOutline(BodyMask(head), HeadOutlineOptions{});
    ASSERT_TRUE(o.valid) << "tilt " << tilt;
    EXPECT_NEAR(o.ellipse.center.x, 160, 3) << "tilt " << tilt;
    EXPECT_NEAR(o.ellipse.center.y, 80, 4) << "tilt " << tilt;
    EXPECT_NEAR(o.ellipse.size.width, 56, 56 * 0.12) << "tilt " << tilt;
    EXPECT_NEAR(o.ellipse.size.height, 72, 72 * 0.12) << "tilt " << tilt;
    EXPECT_NEAR(o.ellipse.angle, tilt, 8) << "tilt " << tilt;
  }
}

TEST(HeadOutlineTest, UprightEllipsePutsTheLongAxisVertical) {
  const cv::RotatedRect e = UprightEllipse(cv::RotatedRect({0, 0}, {80, 60}, 95), 0);
  EXPECT_FLOAT_EQ(e.size.height, 80);
  EXPECT_FLOAT_EQ(e.angle, 5);
  EXPECT_NEAR(EllipseRadius(e, {0, 0}), 0, 1e-9);
}

TEST(HeadOutlineTest, ATallFitIsCutFromTheBottom) {
  const cv::RotatedRect tall({160, 120}, {50, 100}, 10);
  const cv::RotatedRect cut = HeadShaped(tall, 1.6);
  EXPECT_FLOAT_EQ(cut.size.width, 50);
  EXPECT_FLOAT_EQ(cut.size.height, 80);
  EXPECT_FLOAT_EQ(cut.angle, 10);
  // The top of the head, up the tilted axis, stays where it was.
  const auto top = [](const cv::RotatedRect& e) {
    const double a = Rad(e.angle);
    return cv::Point2d(e.center.x + std::sin(a) * e.size.height / 2, e.center.y - std::cos(a) * e.size.height / 2);
  };
  EXPECT_NEAR(cv::norm(top(cut) - top(tall)), 0, 1e-3);
  const cv::RotatedRect head({160, 120}, {50, 70}, 0);
  EXPECT_EQ(HeadShaped(head, 1.6).size, head.size) << "a head-shaped fit is left alone";
}

TEST(SkinModelTest, InnerHistogramPrefersFaceColour) {
  cv::Mat face_mask;
  const cv::Mat face = FaceSprite(30, 0, face_mask, 4);
  cv::Mat frame(200, 200, CV_8UC3, cv::Scalar(40, 120, 200));  // blue surroundings
  face.copyTo(frame(cv::Rect(70, 60, face.cols, face.rows)), face_mask);
  SkinModel skin;
  EXPECT_FALSE(skin.initialised());
  skin.Initialise(frame, cv::RotatedRect({100, 99}, {60, 78}, 0), 0.6);
  ASSERT_TRUE(skin.initialised());
  const cv::Mat p = skin.Likelihood(frame);
  EXPECT_GT(cv::mean(p(cv::Rect(90, 105, 20, 10)))[0], 100);  // cheeks
  EXPECT_LT(cv::mean(p(cv::Rect(5, 5, 40, 40)))[0], 5);
}

// A colour the face shows little of (a flushed forehead) is not skin to the face's own
// histogram, but is against its surroundings, where it is not found at all; the
// surroundings' own colours are not skin to either.
TEST(SkinModelTest, AgainstTheSurroundingsEveryColourOfTheFaceIsSkin) {
  cv::Mat face_mask;
  const cv::Mat face = FaceSprite(30, 0, face_mask, 4);
  cv::Mat frame(200, 200, CV_8UC3, cv::Scalar(40, 120, 200));
  frame(cv::Rect(0, 0, 100, 200)).setTo(cv::Scalar(120, 80, 50));  // a brown wall on the left
  face.copyTo(frame(cv::Rect(70, 60, face.cols, face.rows)), face_mask);
  const cv::Rect forehead(80, 76, 40, 12), cheeks(90, 105, 20, 10), wall(5, 5, 40, 40), blue(150, 5, 40, 40);
  frame(forehead).setTo(cv::Scalar(200, 110, 110));
  SkinModel skin;
  skin.Initialise(frame, cv::RotatedRect({100, 99}, {60, 78}, 0), 0.6);
  const cv::Mat own = skin.Likelihood(frame), against = skin.AgainstSurroundings(frame);
  EXPECT_LT(cv::mean(own(forehead))[0], 128);
  EXPECT_GT(cv::mean(against(forehead))[0], 128);
  for (const cv::Mat& p : {own, against}) {
    EXPECT_GT(cv::mean(p(cheeks))[0], 200);
    EXPECT_LT(cv::mean(p(wall))[0], 5);
    EXPECT_LT(cv::mean(p(blue))[0], 5);
  }
}

struct DarkBlobs {
  cv::Mat cost, mask;
  cv::Point2f left{20, 30}, right{44, 32};
};

DarkBlobs TwoDarkBlobs() {
  DarkBlobs d;
  cv::Mat gray(80, 64, CV_8UC1, cv::Scalar(200));
  cv::ellipse(gray, d.left, {5, 3}, 0, 0, 360, cv::Scalar(40), cv::FILLED);
  cv::ellipse(gray, d.right, {5, 3}, 0, 0, 360, cv::Scalar(40), cv::FILLED);
  d.cost = EyePathCost(gray, {}, 1);
  d.mask = cv::Mat(80, 64, CV_8UC1, cv::Scalar(255));
  return d;
}

TEST(EyePathsTest, ViterbiPathsAvoidTwoDarkBlobsAndLocateThem) {
  const DarkBlobs d = TwoDarkBlobs();
  const EyePathsResult r = FindEyes(d.cost, d.mask, {4, 16, 56, 30}, EyePathsOptions{});
  ASSERT_FALSE(r.paths.empty());
  for (const auto& path : r.paths) {
    for (size_t k = 1; k < path.size(); ++k) {
      EXPECT_EQ(path[k].x - path[k - 1].x, 2);  // always one lattice step right
      EXPECT_LE(std::abs(path[k].y - path[k - 1].y), 2);  // at most one step up or down
    }
    for (const auto& p : path) EXPECT_LT(d.cost.at<unsigned char>(p), 100) << "path through a blob at " << p;
  }
  ASSERT_TRUE(r.eyes.found);
  EXPECT_NEAR(r.eyes.left.x, d.left.x, 2.5);
  EXPECT_NEAR(r.eyes.left.y, d.left.y, 2.5);
  EXPECT_NEAR(r.eyes.right.x, d.right.x, 2.5);
  EXPECT_NEAR(r.eyes.right.y, d.right.y, 2.5);
}

TEST(EyePathsTest, NoEyesOnPlainSkin) {
  const cv::Mat cost(80, 64, CV_8UC1, cv::Scalar(55));
  const EyePathsResult r = FindEyes(cost, cv::Mat(80, 64, CV_8UC1, cv::Scalar(255)), {4, 16, 56, 30}, EyePathsOptions{});
  EXPECT_FALSE(r.eyes.found);
}

// The upright face patch as flat-track makes it: the face filling 64x80.
cv::Mat FacePatch(double feature_shift, bool blotch) {
  cv::Mat mask;
  const cv::Mat rgb = FaceSprite(32, feature_shift, mask, 5);
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  gray.setTo(cv::Scalar(70), ~mask);
  if (blotch) cv::circle(gray, {44, 58}, 9, cv::Scalar(60), cv::FILLED);
  cv::resize(gray, gray, {64, 80});
  return gray;
}

EyePair EyesOf(const cv::Mat& face) {
  cv::Mat mask = cv::Mat::zeros(face.size(), CV_8UC1);
  cv::ellipse(mask, cv::RotatedRect({32, 40}, {57.6f, 72}, 0), cv::Scalar(255), cv::FILLED);
  return FindEyes(EyePathCost(face, {}, 1), mask, {5, 17, 53, 32}, EyePathsOptions{}).eyes;
}

TEST(FrontalDetectorTest, FiresOnAFrontalFace) {
  FrontalDetector detector(FrontalOptions{});
  const cv::Mat face = FacePatch(0, false);
  const EyePair eyes = EyesOf(face);
  ASSERT_TRUE(eyes.found);
  const FrontalResult r = detector.Detect(face, eyes);
  EXPECT_TRUE(r.frontal) << "symmetry " << r.symmetry << " offset " << r.bridge_offset;
  EXPECT_GT(r.symmetry, 0.6);
  EXPECT_LT(r.bridge_offset, 0.03);
}

TEST(FrontalDetectorTest, RejectsATurnedFace) {
  FrontalDetector detector(FrontalOptions{});
  const cv::Mat face = FacePatch(0.3, false);
  const FrontalResult r = detector.Detect(face, EyesOf(face));
  EXPECT_FALSE(r.frontal);
  EXPECT_GT(r.bridge_offset, 0.07);
}

TEST(FrontalDetectorTest, RejectsAnAsymmetricFace) {
  FrontalDetector detector(FrontalOptions{});
  const cv::Mat face = FacePatch(0, true);
  const EyePair eyes = EyesOf(face);
  ASSERT_TRUE(eyes.found);
  const FrontalResult r = detector.Detect(face, eyes);
  EXPECT_FALSE(r.frontal);
  EXPECT_LT(r.symmetry, 0.55) << r.symmetry;
}

TEST(FrontalDetectorTest, MissingCascadeIsAnError) {
  FrontalOptions p;
  p.cascade_path = "/nonexistent/cascade.xml";
  try {
    FrontalDetector detector(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "FrontalDetector: cannot load the cascade '/nonexistent/cascade.xml' (install opencv-data, or leave "
              "cascade_path empty for symmetry only)");
  }
}

// With a cascade, the frontal test needs the caller's face box centred on the outline's
// axis with both eyes inside it (the box is given, so no cascade runs on the cartoon).
TEST(FrontalDetectorTest, WithACascadeTheFaceBoxMustBeCentredAndHoldTheEyes) {
  FrontalDetector detector(DefaultFrontalOptions());
  const cv::Mat face = FacePatch(0, false);
  const EyePair eyes = EyesOf(face);
  ASSERT_TRUE(eyes.found);
  const cv::Rect centred(5, 12, 54, 54);
  const FrontalResult good = detector.Detect(face, eyes, centred);
  EXPECT_TRUE(good.cascade_hit);
  EXPECT_TRUE(good.frontal) << "symmetry " << good.symmetry << " offset " << good.bridge_offset;
  EXPECT_LT(good.box_offset, 0.01);
  const FrontalResult shifted = detector.Detect(face, eyes, cv::Rect(12, 12, 54, 54));
  EXPECT_GT(shifted.box_offset, 0.08);
  EXPECT_FALSE(shifted.frontal);
  EXPECT_FALSE(detector.Detect(face, eyes, cv::Rect(5, 50, 54, 28)).frontal) << "eyes above the box";
  EXPECT_FALSE(detector.Detect(face, eyes).frontal) << "no box";
}

// Behind glasses every path crosses the rims and none finds the eyes; the box says where
// they are, and symmetry about them still tells a frontal face from a turned one.
TEST(FrontalDetectorTest, TheFaceBoxPlacesTheEyesWhenThePathsFindNone) {
  const cv::Rect box(5, 12, 54, 54);
  const EyePair eyes = EyesFromFaceBox(box);
  ASSERT_TRUE(eyes.found);
  EXPECT_FLOAT_EQ(eyes.left.y, eyes.right.y) << "level in the upright patch";
  EXPECT_NEAR((eyes.left.x + eyes.right.x) / 2, box.x + box.width / 2.0, 0.5);
  EXPECT_TRUE(box.contains(cv::Point(eyes.left)) && box.contains(cv::Point(eyes.right)));
  EXPECT_LT(eyes.left.y, box.y + box.height / 2.0) << "above the middle of the box";
  FrontalDetector detector(DefaultFrontalOptions());
  EXPECT_TRUE(detector.Detect(FacePatch(0, false), eyes, box).frontal);
  EXPECT_FALSE(detector.Detect(FacePatch(0, true), eyes, box).frontal) << "asymmetric";
}

// The cascade needs context round a face larger than the patch: the margin gives it, and
// the box comes back in the coordinates of the patch inside the margin.
TEST(FrontalDetectorTest, AMarginRoundThePatchKeepsTheBoxInPatchCoordinates) {
  const cv::Mat photo = cv::imread("/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg", cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(photo.empty()) << "python-matplotlib-data is installed by scripts/install-deps.sh";
  cv::Mat wide;
  cv::resize(photo, wide, {112, 140}, 0, 0, cv::INTER_AREA);
  FaceCascade cascade(kFrontalFaceCascade);
  const std::optional<cv::Rect> found = cascade.Find(wide, (wide.cols - 24) * 2 / 5, {wide.cols / 2.f, wide.rows / 2.f});
  ASSERT_TRUE(found);
  FrontalDetector detector(DefaultFrontalOptions());
  const std::optional<cv::Rect> inner = detector.FindFace(wide, 12);
  ASSERT_TRUE(inner);
  EXPECT_EQ(*inner, *found - cv::Point(12, 12));
}

TEST(FrontalDetectorTest, EyeBandLiesInTheFaceBox) {
  const cv::Rect box(6, 10, 50, 50);
  const cv::Rect band = EyeBand({64, 80}, box);
  EXPECT_EQ(band & box, band);
  EXPECT_GT(band.width, box.width * 8 / 10);
  EXPECT_LT(band.y + band.height, box.y + box.height * 2 / 3) << "above the mouth";
  EXPECT_EQ(EyeBand({64, 80}, cv::Rect(40, 60, 50, 50)) & cv::Rect(0, 0, 64, 80), EyeBand({64, 80}, cv::Rect(40, 60, 50, 50)));
  EXPECT_EQ(EyeBand({64, 80}, std::nullopt), cv::Rect(7, 25, 48, 22));
}

TEST(FaceCascadeTest, AnEmptyPathFindsNothing) {
  FaceCascade none("");
  EXPECT_TRUE(none.empty());
  EXPECT_FALSE(none.Find(cv::Mat(240, 320, CV_8UC1, cv::Scalar(128)), 24, {160, 120}));
  EXPECT_FALSE(FaceCascade(kFrontalFaceCascade).empty());
}

TEST(FaceCascadeTest, OutlineFromFaceBoxSurroundsTheBox) {
  const cv::Rect box(100, 60, 50, 50);
  const cv::RotatedRect o = OutlineFromFaceBox(box);
  EXPECT_NEAR(o.center.x, 125, 0.5);
  EXPECT_GT(o.size.width, box.width);
  EXPECT_GT(o.size.height, o.size.width) << "upright";
  EXPECT_FLOAT_EQ(o.angle, 0);
  // The box's sides (cheeks, brows, mouth) are inside the head; the head reaches above the brows.
  for (const cv::Point2f c : {cv::Point2f(100, 85), cv::Point2f(150, 85), cv::Point2f(125, 60), cv::Point2f(125, 110)})
    EXPECT_LT(EllipseRadius(o, c), 1.0) << c;
  EXPECT_LT(o.center.y - o.size.height / 2, box.y);
}

TEST(OrientationHoldTest, HoldsTheLastOrientationWithFallingConfidenceThenLetsGo) {
  OrientationHold hold(3);
  EXPECT_FALSE(hold.Unoriented()) << "nothing measured yet";
  hold.Oriented({10, -5, 2});
  double previous = 1;
  for (int i = 0; i < 3; ++i) {
    const auto held = hold.Unoriented();
    ASSERT_TRUE(held) << i;
    EXPECT_DOUBLE_EQ(held->first.yaw, 10);
    EXPECT_DOUBLE_EQ(held->first.pitch, -5);
    EXPECT_LT(held->second, previous);
    EXPECT_GT(held->second, 0);
    previous = held->second;
  }
  EXPECT_FALSE(hold.Unoriented()) << "too old";
  hold.Oriented({1, 2, 3});
  ASSERT_TRUE(hold.Unoriented());
  hold.Reset();
  EXPECT_FALSE(hold.Unoriented()) << "a new head has no orientation to hold";
}

TEST(TrackerMeshTest, RecoversAKnownSimilarity) {
  const cv::Mat a = Texture({320, 240}, 30, 230, 1.5, 6);
  const cv::RotatedRect outline({160, 120}, {90, 110}, 0);
  const double scale = 1.04, theta = Rad(3);
  cv::Mat m = cv::getRotationMatrix2D({160, 120}, -3, scale);
  m.at<double>(0, 2) += 2.5;
  m.at<double>(1, 2) -= 1.5;
  cv::Mat b;
  cv::warpAffine(a, b, m, a.size(), cv::INTER_LINEAR, cv::BORDER_REFLECT);
  TrackerMesh mesh(TrackerMeshOptions{});
  mesh.Populate(a, outline);
  const size_t placed = mesh.nodes().size();
  ASSERT_GT(placed, 80u);
  const auto motion = mesh.Track(a, b);
  ASSERT_TRUE(motion);
  EXPECT_NEAR(motion->scale, scale, 0.005);
  EXPECT_NEAR(motion->theta, theta, 0.003);
  for (const cv::Point2d p : {cv::Point2d(130, 90), cv::Point2d(190, 150)}) {
    const cv::Point2d truth(m.at<double>(0, 0) * p.x + m.at<double>(0, 1) * p.y + m.at<double>(0, 2),
                            m.at<double>(1, 0) * p.x + m.at<double>(1, 1) * p.y + m.at<double>(1, 2));
    const cv::Point2d got = motion->Apply(p);
    EXPECT_NEAR(got.x, truth.x, 0.3);
    EXPECT_NEAR(got.y, truth.y, 0.3);
  }
  EXPECT_GT(mesh.nodes().size(), placed * 9 / 10);
}

TEST(SimilarityTest, TowardGoesPartOfTheWayAndTurnsTheShortWay) {
  const Similarity from{2, CV_PI - 0.1, {0, 0}}, to{8, -CV_PI + 0.1, {10, -4}};
  const Similarity half = from.Toward(to, 0.5);
  EXPECT_NEAR(half.scale, 4, 1e-9);                      // geometric
  EXPECT_NEAR(std::cos(half.theta), -1, 1e-9);           // across pi, not through 0
  EXPECT_NEAR(half.t.x, 5, 1e-9);
  EXPECT_NEAR(half.t.y, -2, 1e-9);
  const Similarity whole = from.Toward(to, 1);
  EXPECT_NEAR(std::remainder(whole.theta - to.theta, 2 * CV_PI), 0, 1e-9);
  EXPECT_NEAR(whole.scale, 8, 1e-9);
}

TEST(TrackerMeshTest, DestroysTrackersThatMisbehave) {
  const cv::Mat base = Texture({320, 240}, 30, 230, 1.5, 7);
  const cv::RotatedRect outline({160, 120}, {100, 120}, 0);
  const cv::Rect patch(150, 110, 24, 24);
  TrackerMesh mesh(TrackerMeshOptions{});
  mesh.Populate(base, outline);
  cv::Mat prev = base;
  for (int f = 1; f <= 3; ++f) {
    cv::Mat cur;
    cv::warpAffine(base, cur, cv::Mat((cv::Mat_<double>(2, 3) << 1, 0, f, 0, 1, 0)), base.size(), cv::INTER_LINEAR,
                   cv::BORDER_REFLECT);
    // One part of the head changes appearance each frame (say, an occlusion).
    Texture(patch.size(), 30, 230, 1.0, 100 + f).copyTo(cur(patch));
    mesh.Track(prev, cur);
    prev = cur;
  }
  const cv::Rect inner(patch.x + 5, patch.y + 5, patch.width - 10, patch.height - 10);
  int inside = 0;
  for (const auto& n : mesh.nodes()) inside += inner.contains(n.p);
  EXPECT_EQ(inside, 0);
  EXPECT_GT(mesh.nodes().size(), 50u);
  mesh.Prune(cv::RotatedRect({160, 120}, {40, 40}, 0));
  for (const auto& n : mesh.nodes()) EXPECT_LE(std::hypot(n.p.x - 160, n.p.y - 120), 20 * 0.92 + 1e-3);
}

TEST(ParallelRegionTest, FollowsThePeakOfRotationFlowAfterOutlineTranslation) {
  const cv::RotatedRect before({160, 120}, {80, 100}, 0), after({163, 120}, {80, 100}, 0);
  const cv::Point2f peak(172, 112);  // where the rotation flow is largest
  std::vector<cv::Point2f> prev, cur;
  for (int y = 75; y <= 165; y += 6)
    for (int x = 125; x <= 195; x += 6) {
      const cv::Point2f p(static_cast<float>(x), static_cast<float>(y));
      const float d2 = static_cast<float>((p - peak).dot(p - peak));
      const float rotation = 2.f * std::exp(-d2 / (2 * 15.f * 15.f));
      prev.push_back(p);
      cur.push_back(p + cv::Point2f(3.f + rotation, 0));  // the outline moved 3 px too
    }
  ParallelRegionOptions params;
  params.max_offset = 0.5;  // the thesis' flow-peak placement, off by default
  ParallelRegion region(params);
  for (int i = 0; i < 40; ++i) region.Update(prev, cur, before, after);
  ParallelRegion centred(ParallelRegionOptions{});
  for (int i = 0; i < 40; ++i) centred.Update(prev, cur, before, after);
  EXPECT_EQ(centred.Centre(after), after.center);
  const cv::Point2f c = region.Centre(after);
  const cv::Point2f moved = peak + cv::Point2f(3, 0);  // the peak in the current frame
  EXPECT_NEAR(c.x, moved.x, 3);
  EXPECT_NEAR(c.y, moved.y, 3);
  EXPECT_TRUE(region.Contains(after, moved));
  EXPECT_FALSE(region.Contains(after, {125, 165}));
}

TEST(ParallelRegionTest, PureTranslationCarriesNoEvidence) {
  const cv::RotatedRect before({160, 120}, {80, 100}, 0), after({165, 118}, {80, 100}, 0);
  std::vector<cv::Point2f> prev{{150, 110}, {170, 130}, {160, 140}}, cur;
  for (const auto& p : prev) cur.push_back(p + cv::Point2f(5, -2));
  ParallelRegionOptions params;
  params.max_offset = 0.5;  // the flow-peak placement, which this evidence would move
  ParallelRegion region(params);
  region.Update(prev, cur, before, after);
  EXPECT_EQ(region.offset(), cv::Point2d(0, 0));
}

TEST(EllipsoidPoseTest, SurfaceCoordinatesRoundTrip) {
  const EllipsoidHead head;
  for (const double u : {-0.9, -0.2, 0.0, 0.5, 1.1})
    for (const double v : {-0.6, 0.0, 0.4}) {
      const cv::Point2d uv = AnglesFromSurface(head, SurfaceFromAngles(head, u, v));
      EXPECT_NEAR(uv.x, u, 1e-6);
      EXPECT_NEAR(uv.y, v, 1e-6);
    }
}

TEST(EllipsoidPoseTest, EulerRoundTripsThroughFlatTrackView) {
  const EllipsoidHead head;
  const Eigen::Vector3d ray = Eigen::Vector3d(0.15, -0.1, 1).normalized();
  for (const double yaw : {-40.0, -15.0, 0.0, 20.0, 40.0})
    for (const double pitch : {-25.0, 0.0, 25.0})
      for (const double roll : {-20.0, 0.0, 10.0}) {
        const FlatTrackView view = ViewFromEuler(head, {yaw, pitch, roll}, ray);
        const EulerDeg back = EulerFromView(head, view, ray);
        EXPECT_NEAR(back.yaw, yaw, 0.05) << yaw << " " << pitch << " " << roll;
        EXPECT_NEAR(back.pitch, pitch, 0.05) << yaw << " " << pitch << " " << roll;
        EXPECT_NEAR(back.roll, roll, 0.05) << yaw << " " << pitch << " " << roll;
      }
}

TEST(EllipsoidPoseTest, SignsFollowTheImage) {
  const EllipsoidHead head;
  const Eigen::Vector3d ahead(0, 0, 1);
  // Face turned to image left: the camera now faces a point right of the front point.
  EXPECT_GT(ViewFromEuler(head, {30, 0, 0}, ahead).s.x, 0.3);
  // Face tipped down: the camera faces the forehead, above the front point.
  EXPECT_LT(ViewFromEuler(head, {0, 20, 0}, ahead).s.y, -0.2);
  // Clockwise roll turns the surface's x axis clockwise in the image.
  EXPECT_NEAR(ViewFromEuler(head, {0, 0, 12}, ahead).theta, Rad(12), 1e-9);
}


TEST(PartOptionsTest, EachPartNamesItsFieldsOutOfRange) {
  std::string error;
  TwoLayerOptions two_layer;
  EXPECT_TRUE(two_layer.IsValid(&error)) << error;
  two_layer.diff_threshold = 300;
  two_layer.detect_span = 0;
  EXPECT_FALSE(two_layer.IsValid(&error));
  EXPECT_EQ(error, "diff_threshold 300 is not in [0, 255]; detect_span 0 is not > 0");
  EXPECT_THROW(TwoLayerModel{two_layer}, std::invalid_argument);

  HeadOutlineOptions outline;
  EXPECT_TRUE(outline.IsValid(&error)) << error;
  outline.num_probes = 4;
  outline.max_aspect = 0.5;
  EXPECT_FALSE(outline.IsValid(&error));
  EXPECT_EQ(error, "num_probes 4 is not >= 5; max_aspect 0.5 is not >= 1");

  EyePathsOptions eyes;
  EXPECT_TRUE(eyes.IsValid(&error)) << error;
  eyes.max_separation = 0.2;
  eyes.max_tilt_deg = 90;
  EXPECT_FALSE(eyes.IsValid(&error));
  EXPECT_EQ(error, "max_separation 0.2 is not in [min_separation 0.3, 1]; max_tilt_deg 90 is not in [0, 90)");

  FrontalOptions frontal;
  EXPECT_TRUE(frontal.IsValid(&error)) << error;
  frontal.min_symmetry = std::numeric_limits<double>::quiet_NaN();
  frontal.max_eye_tilt_deg = -5;
  EXPECT_FALSE(frontal.IsValid(&error));
  EXPECT_EQ(error, "min_symmetry nan is not finite; max_eye_tilt_deg -5 is not in [0, 90]");
  EXPECT_THROW(FrontalDetector{frontal}, std::invalid_argument);

  TrackerMeshOptions mesh;
  EXPECT_TRUE(mesh.IsValid(&error)) << error;
  mesh.patch_px = 2;
  mesh.outline_margin = 1.5;
  EXPECT_FALSE(mesh.IsValid(&error));
  EXPECT_EQ(error, "patch_px 2 is not >= 3; outline_margin 1.5 is not in (0, 1]");
  EXPECT_THROW(TrackerMesh{mesh}, std::invalid_argument);

  ParallelRegionOptions region;
  EXPECT_TRUE(region.IsValid(&error)) << error;
  region.extent = 0;
  region.smoothing = 2;
  EXPECT_FALSE(region.IsValid(&error));
  EXPECT_EQ(error, "extent 0 is not in (0, 1]; smoothing 2 is not in [0, 1]");
  EXPECT_THROW(ParallelRegion{region}, std::invalid_argument);
}

}  // namespace
}  // namespace gazed::headpose
