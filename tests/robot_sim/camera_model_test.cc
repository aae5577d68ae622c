#include "robot_sim/render/camera_model.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

namespace gazed::render {
namespace {

TEST(CameraModelTest, FromFieldOfViewCentresThePrincipalPointOnPixelCentres) {
  const CameraModel camera = CameraModel::FromFieldOfView(320, 240, std::numbers::pi / 3);
  EXPECT_EQ(camera.width, 320);
  EXPECT_EQ(camera.height, 240);
  EXPECT_NEAR(camera.fx, 160 / std::tan(std::numbers::pi / 6), 1e-9);
  EXPECT_EQ(camera.fy, camera.fx);
  EXPECT_EQ(camera.cx, 159.5);
  EXPECT_EQ(camera.cy, 119.5);
  // The image edges (u = -0.5 and u = width - 0.5) lie at +-fov/2.
  EXPECT_NEAR(camera.Project({-std::tan(std::numbers::pi / 6), 0, 1}).x(), -0.5, 1e-9);
  EXPECT_NEAR(camera.Project({std::tan(std::numbers::pi / 6), 0, 1}).x(), 319.5, 1e-9);
}

TEST(CameraModelTest, DefaultsAreSixtyDegreesAtQvga) {
  const CameraModel expected = CameraModel::FromFieldOfView(320, 240, std::numbers::pi / 3);
  const CameraModel defaults;
  EXPECT_NEAR(defaults.fx, expected.fx, 0.1);
  EXPECT_NEAR(defaults.fy, expected.fy, 0.1);
  EXPECT_EQ(defaults.cx, expected.cx);
  EXPECT_EQ(defaults.cy, expected.cy);
}

TEST(CameraModelTest, ProjectIsThePinholeModel) {
  CameraModel camera;
  camera.fx = 300;
  camera.fy = 310;
  camera.cx = 150.25;
  camera.cy = 125.75;
  const Eigen::Vector2d uv = camera.Project({0.2, -0.1, 2.0});
  EXPECT_DOUBLE_EQ(uv.x(), 300 * 0.1 + 150.25);
  EXPECT_DOUBLE_EQ(uv.y(), 310 * -0.05 + 125.75);
}

TEST(CameraModelTest, FromFieldOfViewRejectsBadArguments) {
  try {
    CameraModel::FromFieldOfView(0, 240, 1.0);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "gazed::render::CameraModel::FromFieldOfView: need width, height >= 1 and a "
                 "horizontal field of view in (0, pi) radians; got 0 x 240, 1 rad");
  }
  EXPECT_THROW(CameraModel::FromFieldOfView(320, 240, 0), std::invalid_argument);
  EXPECT_THROW(CameraModel::FromFieldOfView(320, 240, std::numbers::pi),
               std::invalid_argument);
}

TEST(CameraModelTest, IsValidNamesTheOffendingField) {
  std::string error;
  CameraModel camera;
  EXPECT_TRUE(camera.IsValid(&error));
  EXPECT_EQ(error, "");
  camera.fy = 0;
  EXPECT_FALSE(camera.IsValid(&error));
  EXPECT_EQ(error, "focal lengths fx = 277.1, fy = 0 must be finite and > 0");
  camera = CameraModel{};
  camera.far_m = camera.near_m;
  EXPECT_FALSE(camera.IsValid(&error));
  EXPECT_EQ(error,
            "clipping distances near_m = 0.02, far_m = 0.02 must satisfy 0 < near_m < far_m "
            "< inf");
  camera = CameraModel{};
  camera.width = 0;
  EXPECT_FALSE(camera.IsValid(nullptr));
}

}  // namespace
}  // namespace gazed::render
