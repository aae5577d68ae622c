#include "common/units.h"
#include "headpose/baseline/landmark_baseline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "headpose/baseline/draw_landmarks.h"

namespace gazed::headpose {
namespace {

// Grace Hopper, public domain, from Debian's python-matplotlib-data: an upright,
// near-frontal face about 200 px wide in a 512x600 photograph.
const char* const kPhoto = "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg";

cv::Mat Photo() {
  const cv::Mat bgr = cv::imread(kPhoto, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error(std::string("cannot read ") + kPhoto + " (python-matplotlib-data)");
  cv::Mat photo;
  cv::cvtColor(bgr, photo, cv::COLOR_BGR2RGB);  // the trackers take RGB
  return photo;
}

// Rotated about the image centre, clockwise on screen for positive `degrees`.
cv::Mat RotatedClockwise(const cv::Mat& image, double degrees) {
  const cv::Point2f centre((image.cols - 1) * 0.5f, (image.rows - 1) * 0.5f);
  cv::Mat rotated;
  cv::warpAffine(image, rotated, cv::getRotationMatrix2D(centre, -degrees, 1.0), image.size(), cv::INTER_LINEAR,
                 cv::BORDER_REPLICATE);
  return rotated;
}

TEST(LandmarkBaselineTest, FindsTheFaceAndItsLandmarksInAPhotograph) {
  LandmarkBaseline baseline;
  const cv::Mat photo = Photo();
  const LandmarkPose pose = baseline.Track(photo);
  ASSERT_TRUE(pose.found);
  EXPECT_TRUE(pose.detected);
  ASSERT_EQ(pose.landmarks.size(), 68u);
  // The face fills the middle of the upper half of the photograph.
  EXPECT_GT(pose.face_box.width, 120);
  EXPECT_LT(pose.face_box.width, 300);
  const cv::Point face_centre = (pose.face_box.tl() + pose.face_box.br()) / 2;
  EXPECT_NEAR(face_centre.x, photo.cols / 2, 60);
  EXPECT_LT(face_centre.y, photo.rows / 2);
  // dlib's box is tight: the jaw line may cross its sides and the chin its bottom edge by a little.
  const int margin = pose.face_box.width / 8;
  const cv::Rect loose(pose.face_box.x - margin, pose.face_box.y - margin, pose.face_box.width + 2 * margin,
                       pose.face_box.height + 2 * margin);
  for (const cv::Point2f& p : pose.landmarks) EXPECT_TRUE(loose.contains(p)) << p;
  // The eyes (36..47) are above the nose tip (30), which is above the mouth (48..67).
  EXPECT_LT(pose.landmarks[36].y, pose.landmarks[30].y);
  EXPECT_LT(pose.landmarks[30].y, pose.landmarks[57].y);
  EXPECT_LT(pose.landmarks[36].x, pose.landmarks[45].x);
  EXPECT_GT(pose.confidence, 0.3);  // measured 0.57: RMS reprojection 4% of the eye distance
}

TEST(LandmarkBaselineTest, NearFrontalPhotographHasSmallAnglesAndAPlausibleDistance) {
  LandmarkBaseline baseline;
  const LandmarkPose pose = baseline.Track(Photo());
  ASSERT_TRUE(pose.found);
  // Measured (focal length = image width): yaw 3.3, pitch 16.5, roll -3.5 deg. The face
  // is 7 deg above the optical axis, so facing the lens is itself about +7 deg of pitch
  // (tipped down) in the camera frame; the rest is her pose and the generic face's misfit
  // on one person, which leaves a fixed pitch offset of about 10 deg (a longer focal
  // length gives 10-13 deg). The bounds leave a few degrees over those.
  const double line_of_sight_pitch = Deg(std::atan2(-pose.translation_m.y(), pose.translation_m.z()));
  EXPECT_LT(std::abs(pose.euler.yaw), 6);
  EXPECT_LT(std::abs(pose.euler.pitch - line_of_sight_pitch), 12);
  EXPECT_LT(std::abs(pose.euler.roll), 6);
  // Face about 120 px between the outer eye corners at f = 512 px: about 0.35 m away.
  EXPECT_GT(pose.translation_m.z(), 0.25);
  EXPECT_LT(pose.translation_m.z(), 1.0);
}

TEST(LandmarkBaselineTest, MirroredPhotographMirrorsYawAndRoll) {
  LandmarkBaseline baseline;
  const cv::Mat photo = Photo();
  const LandmarkPose pose = baseline.Track(photo);
  cv::Mat mirrored;
  cv::flip(photo, mirrored, 1);
  baseline.Reset();
  const LandmarkPose mirror = baseline.Track(mirrored);
  ASSERT_TRUE(pose.found);
  ASSERT_TRUE(mirror.found);
  EXPECT_NE(pose.euler.yaw > 0, mirror.euler.yaw > 0) << pose.euler.yaw << " " << mirror.euler.yaw;
  // dlib's landmarks on the mirror image are not the mirrored landmarks, so the angles
  // differ a little (measured: yaw 3.3 / -1.9, roll -3.5 / 3.1, pitch 16.5 / 13.0).
  EXPECT_NEAR(mirror.euler.yaw, -pose.euler.yaw, 2);
  EXPECT_NEAR(mirror.euler.roll, -pose.euler.roll, 2);
  EXPECT_NEAR(mirror.euler.pitch, pose.euler.pitch, 5);
}

TEST(LandmarkBaselineTest, ClockwiseImageRotationIsPositiveRoll) {
  LandmarkBaseline baseline;
  const cv::Mat photo = Photo();
  const LandmarkPose upright = baseline.Track(photo);
  for (const double degrees : {10.0, -10.0}) {
    baseline.Reset();
    const LandmarkPose turned = baseline.Track(RotatedClockwise(photo, degrees));
    ASSERT_TRUE(upright.found);
    ASSERT_TRUE(turned.found);
    // Measured +11.3 and -12.2 deg: the landmarks move a little differently on a
    // rotated face (yaw jumps by up to 11 deg too, so it is not checked here).
    EXPECT_NEAR(turned.euler.roll - upright.euler.roll, degrees, 3) << degrees;
  }
}

TEST(LandmarkBaselineTest, UsesTheGivenCameraIntrinsics) {
  const cv::Mat photo = Photo();
  const LandmarkPose standard = LandmarkBaseline().Track(photo);
  ASSERT_TRUE(standard.found);
  LandmarkBaselineOptions params;
  params.focal_px = 2.0 * photo.cols;
  params.principal_point = cv::Point2d(standard.landmarks[30]);  // the nose tip, the face's origin
  const LandmarkPose pose = LandmarkBaseline(params).Track(photo);
  ASSERT_TRUE(pose.found);
  // Twice the focal length, the same image: about twice as far (the face's own depth
  // keeps it from being exactly twice).
  EXPECT_NEAR(pose.translation_m.z() / standard.translation_m.z(), 2.0, 0.1);
  // The origin projects to the principal point, so it lies on the optical axis.
  EXPECT_NEAR(pose.translation_m.x(), 0, 0.003);
  EXPECT_NEAR(pose.translation_m.y(), 0, 0.003);
}

TEST(LandmarkBaselineTest, TracksFromThePreviousLandmarksBetweenDetections) {
  LandmarkBaselineOptions params;
  params.redetect_every = 3;
  LandmarkBaseline baseline(params);
  const cv::Mat photo = Photo();
  const LandmarkPose first = baseline.Track(photo);
  ASSERT_TRUE(first.found);
  EXPECT_TRUE(first.detected);
  for (int frame = 1; frame <= 6; ++frame) {
    const LandmarkPose pose = baseline.Track(photo);
    ASSERT_TRUE(pose.found) << frame;
    EXPECT_EQ(pose.detected, frame % 3 == 0) << frame;
    EXPECT_NEAR(pose.euler.yaw, first.euler.yaw, 1) << frame;
    EXPECT_NEAR(pose.euler.pitch, first.euler.pitch, 1) << frame;
    EXPECT_NEAR(pose.euler.roll, first.euler.roll, 1) << frame;
    EXPECT_LT(cv::norm(pose.landmarks[30] - first.landmarks[30]), 3) << frame;
  }
  baseline.Reset();
  EXPECT_TRUE(baseline.Track(photo).detected);
}

TEST(LandmarkBaselineTest, FollowsAFaceThatMovesBetweenFrames) {
  LandmarkBaselineOptions params;
  params.redetect_every = 0;
  LandmarkBaseline baseline(params);
  const cv::Mat photo = Photo();
  const LandmarkPose first = baseline.Track(photo);
  ASSERT_TRUE(first.found);
  cv::Mat moved;
  const cv::Matx23d shift(1, 0, 15, 0, 1, 10);  // 15 px right, 10 px down: a tenth of the face
  cv::warpAffine(photo, moved, shift, photo.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  const LandmarkPose pose = baseline.Track(moved);
  ASSERT_TRUE(pose.found);
  EXPECT_FALSE(pose.detected);
  EXPECT_NEAR(pose.landmarks[30].x - first.landmarks[30].x, 15, 3);
  EXPECT_NEAR(pose.landmarks[30].y - first.landmarks[30].y, 10, 3);
}

TEST(LandmarkBaselineTest, UpsamplingFindsFacesBelowTheDetectorsSize) {
  cv::Mat small;
  cv::resize(Photo(), small, {}, 0.25, 0.25, cv::INTER_AREA);  // the face is about 50 px
  LandmarkBaseline plain;
  EXPECT_FALSE(plain.Track(small).found);
  LandmarkBaselineOptions params;
  params.detect_upsample = 1;
  LandmarkBaseline upsampled(params);
  EXPECT_TRUE(upsampled.Track(small).found);
}

// Between detections (every 30 frames) the shape predictor fits a face to whatever is in
// the box, a blank wall too: the face box's lack of contrast loses it at once.
TEST(LandmarkBaselineTest, NoFaceIsNotFoundAndAFaceThatLeavesIsLost) {
  LandmarkBaseline baseline;
  const cv::Mat blank(240, 320, CV_8UC3, cv::Scalar(128, 128, 128));
  const LandmarkPose nothing = baseline.Track(blank);
  EXPECT_FALSE(nothing.found);
  EXPECT_TRUE(nothing.landmarks.empty());

  const cv::Mat photo = Photo();
  ASSERT_TRUE(baseline.Track(photo).found);
  const cv::Mat empty_room(photo.size(), CV_8UC3, cv::Scalar(90, 100, 110));
  EXPECT_FALSE(baseline.Track(empty_room).found);
  EXPECT_FALSE(baseline.Track(empty_room).found);
}

TEST(LandmarkBaselineTest, RejectsEmptyAndNonRgbImages) {
  LandmarkBaseline baseline;
  EXPECT_THROW(baseline.Track(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(baseline.Track(cv::Mat(240, 320, CV_8UC1, cv::Scalar(0))), std::invalid_argument);
  EXPECT_THROW(baseline.Track(cv::Mat(240, 320, CV_32FC3, cv::Scalar(0, 0, 0))), std::invalid_argument);
}

TEST(LandmarkBaselineTest, MissingOrCorruptModelNamesThePathAndThePackage) {
  LandmarkBaselineOptions params;
  params.model_path = "/nonexistent/shape_predictor_68_face_landmarks.dat";
  try {
    LandmarkBaseline baseline(params);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(params.model_path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("libdlib-data"), std::string::npos) << e.what();
  }
  params.model_path = ::testing::TempDir() + "corrupt_landmark_model.dat";
  std::ofstream(params.model_path) << "not a dlib shape predictor";
  try {
    LandmarkBaseline baseline(params);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(params.model_path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("libdlib-data"), std::string::npos) << e.what();
  }
}

TEST(LandmarkBaselineTest, DrawsTheLandmarksOnTheFaceOnly) {
  LandmarkBaseline baseline;
  const cv::Mat photo = Photo();
  const LandmarkPose pose = baseline.Track(photo);
  ASSERT_TRUE(pose.found);
  cv::Mat drawn = photo.clone();
  DrawLandmarks(drawn, pose);
  cv::Mat changed;
  cv::cvtColor(cv::abs(drawn - photo) + cv::abs(photo - drawn), changed, cv::COLOR_RGB2GRAY);
  const cv::Rect around(pose.face_box.x - 20, pose.face_box.y - 20, pose.face_box.width + 40, pose.face_box.height + 40);
  EXPECT_GT(cv::countNonZero(changed(around & cv::Rect(cv::Point(), photo.size()))), 200);
  changed(around & cv::Rect(cv::Point(), photo.size())).setTo(0);
  EXPECT_EQ(cv::countNonZero(changed), 0);
}


TEST(LandmarkBaselineTest, OptionsNameEachFieldOutOfRange) {
  LandmarkBaselineOptions options;
  EXPECT_TRUE(options.IsValid(nullptr));
  options.model_path.clear();
  options.focal_px = -300;
  options.detect_upsample = 5;
  options.max_reprojection_error = 0;
  options.min_face_contrast = -1;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "model_path '' is not a file; focal_px -300 is not > 0; detect_upsample 5 is not in [0, 4]; "
                   "max_reprojection_error 0 is not > 0; min_face_contrast -1 is not >= 0");
  EXPECT_THROW(LandmarkBaseline{options}, std::invalid_argument);
}

}  // namespace
}  // namespace gazed::headpose
