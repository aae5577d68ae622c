// The head model's texture puts a photo's eyes where the model's eyes are.
#include "robot_sim/render/head_model.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace gazed::render {
namespace {

// Texel (column, row) of the head-frame point on the ellipsoid at lateral y and height z
// on the front, by MakeEllipsoid's cylindrical mapping.
cv::Point Texel(const HeadModel& m, double y, double z, cv::Size size) {
  const double x = m.radii.x() * std::sqrt(1 - y * y / (m.radii.y() * m.radii.y()) - z * z / (m.radii.z() * m.radii.z()));
  const double u = 0.5 + std::atan2(y, x) / (2 * M_PI), v = (1 - z / m.radii.z()) / 2;
  return {static_cast<int>(u * size.width), static_cast<int>(v * size.height)};
}

TEST(HeadModelTest, PhotoEyesLandOnTheModelsEyesAndHairCoversTheBack) {
  // A synthetic portrait: skin face, brown hair band on top, two black eyes 60 px apart.
  cv::Mat photo(240, 200, CV_8UC3, cv::Scalar(220, 180, 150));
  photo(cv::Rect(0, 0, 200, 40)).setTo(cv::Scalar(90, 60, 30));
  cv::circle(photo, {70, 120}, 5, cv::Scalar(0, 0, 0), cv::FILLED);
  cv::circle(photo, {130, 120}, 5, cv::Scalar(0, 0, 0), cv::FILLED);
  const FacePhoto face{"synthetic", "", "", "", {70, 120}, {130, 120}};
  const HeadModel model;
  const cv::Size size(1024, 512);
  const cv::Mat texture = MakeHeadTexture(photo, face, model, size);
  ASSERT_EQ(texture.size(), size);
  const double half = model.eye_separation_m / 2;
  // The eye on the image's left is the subject's right eye: the head's -y side.
  EXPECT_LT(texture.at<cv::Vec3b>(Texel(model, -half, model.eye_height_m, size))[0], 40);
  EXPECT_LT(texture.at<cv::Vec3b>(Texel(model, half, model.eye_height_m, size))[0], 40);
  const cv::Vec3b between = texture.at<cv::Vec3b>(Texel(model, 0, model.eye_height_m, size));
  EXPECT_NEAR(between[0], 220, 5);
  const cv::Vec3b back = texture.at<cv::Vec3b>(size.height / 4, 2);  // behind the head, above the eyes
  EXPECT_NEAR(back[0], 90, 5) << "hair colour sampled above the forehead";
}

TEST(HeadModelTest, BadPhotosAndUnknownFacesAreClearErrors) {
  const FacePhoto face{"f", "", "", "", {10, 10}, {11, 10}};
  EXPECT_THROW(MakeHeadTexture(cv::Mat(), face, {}), std::invalid_argument);
  EXPECT_THROW(MakeHeadTexture(cv::Mat(50, 50, CV_8UC3), face, {}), std::invalid_argument);  // eyes 1 px apart
  const std::vector<FacePhoto> catalogue = LoadFaceCatalogue(DefaultFaceCatalogue());
  ASSERT_GE(catalogue.size(), 3u);
  try {
    FindFace(catalogue, "astronaut", "/nonexistent");
    FAIL() << "found a photo that is not there";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fetch-faces.sh"), std::string::npos) << e.what();
  }
  EXPECT_THROW(FindFace(catalogue, "nobody", "/tmp"), std::runtime_error);
  EXPECT_THROW(LoadFaceCatalogue("/nonexistent.json"), std::runtime_error);
}

}  // namespace
}  // namespace gazed::render
