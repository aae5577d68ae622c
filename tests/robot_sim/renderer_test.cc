#include "robot_sim/render/renderer.h"

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace gazed::render {
namespace {

// Pixel centroid (column, row) of the pixels whose id is `id`; `count` gets their number.
Eigen::Vector2d MaskCentroid(const cv::Mat& ids, uint16_t id, int* count) {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  *count = 0;
  for (int row = 0; row < ids.rows; ++row) {
    for (int col = 0; col < ids.cols; ++col) {
      if (ids.at<uint16_t>(row, col) != id) continue;
      sum += Eigen::Vector2d(col, row);
      ++*count;
    }
  }
  return *count > 0 ? Eigen::Vector2d(sum / *count) : sum;
}

// Centre of the ellipse that a sphere (centre p_C in the optical frame, radius r) projects
// to: along the radial direction its ends are at tan(theta -+ alpha), where theta is the
// centre's angle off the axis and alpha the sphere's angular radius. Not the projection of
// the centre, which it approaches as alpha or theta -> 0.
Eigen::Vector2d SphereImageCentre(const CameraModel& camera, const Eigen::Vector3d& p_C,
                                  double r) {
  const double theta = std::acos(p_C.z() / p_C.norm());
  const double alpha = std::asin(r / p_C.norm());
  const double rho = (std::tan(theta + alpha) + std::tan(theta - alpha)) / 2;
  const double phi = std::atan2(p_C.y(), p_C.x());
  return {camera.fx * rho * std::cos(phi) + camera.cx,
          camera.fy * rho * std::sin(phi) + camera.cy};
}

// Reference: the mask of a perfect sphere (centre p_C, radius r) sampled at pixel centres,
// by casting the ray of each pixel (c, r) through the pinhole model.
cv::Mat RayCastSphereMask(const CameraModel& camera, const Eigen::Vector3d& p_C, double r) {
  cv::Mat mask(camera.height, camera.width, CV_8UC1);
  for (int row = 0; row < camera.height; ++row) {
    for (int col = 0; col < camera.width; ++col) {
      const Eigen::Vector3d ray((col - camera.cx) / camera.fx, (row - camera.cy) / camera.fy,
                                1);
      mask.at<uint8_t>(row, col) = p_C.cross(ray).norm() / ray.norm() < r ? 255 : 0;
    }
  }
  return mask;
}

Eigen::Isometry3d Translation(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, /*overwrite=*/0);
    renderer_ = Renderer::Create();
  }

  // Renders with the camera's optical frame as the world frame.
  void RenderInCameraFrame(const std::vector<Instance>& scene, const Light& light) {
    renderer_->Render(camera_, Eigen::Isometry3d::Identity(), scene, light, &rgb_, &ids_);
  }

  std::unique_ptr<Renderer> renderer_;
  CameraModel camera_ = CameraModel::FromFieldOfView(320, 240, 1.0);
  cv::Mat rgb_, ids_;
};

TEST_F(RendererTest, ReportsTheContext) {
  EXPECT_NE(renderer_->gl_description().find("OpenGL"), std::string::npos);
  EXPECT_GE(renderer_->max_image_size(), 4096);
}

// (1) Projection: the id mask of a small sphere is the ray-cast mask of a perfect sphere
// (pixel centres sampled, so a half-pixel convention error would move ~60 pixels), and its
// centroid sits on the pinhole projection of the centre within 1 px and on the exact
// ellipse centre within 0.2 px, for a general camera pose and intrinsics.
TEST_F(RendererTest, SphereMaskMatchesThePinholeProjection) {
  camera_.fx = 300;
  camera_.fy = 310;
  camera_.cx = 150.3;
  camera_.cy = 125.7;
  const float radius = 0.04f;
  const int sphere = renderer_->AddMesh(MakeSphere(radius, 128, 64), Material{});
  const Eigen::Isometry3d X_WorldCamera =
      Translation(0.4, -1.2, 0.9) *
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, -0.5, 1).normalized());
  for (const Eigen::Vector3d& p_C :
       {Eigen::Vector3d(0, 0, 0.8), Eigen::Vector3d(0.25, -0.15, 0.8),
        Eigen::Vector3d(-0.3, 0.2, 0.9), Eigen::Vector3d(0.1, 0.3, 1.3)}) {
    SCOPED_TRACE(::testing::Message() << "p_C = " << p_C.transpose());
    const Instance instance{
        sphere, Eigen::Isometry3d(Eigen::Translation3d(X_WorldCamera * p_C)), 7};
    renderer_->Render(camera_, X_WorldCamera, {instance}, Light{}, &rgb_, &ids_);
    const cv::Mat reference = RayCastSphereMask(camera_, p_C, radius);
    const int disagreeing = cv::countNonZero((ids_ == 7) != reference);
    EXPECT_LE(disagreeing, 2) << "of " << cv::countNonZero(reference) << " pixels";
    int count = 0;
    const Eigen::Vector2d centroid = MaskCentroid(ids_, 7, &count);
    EXPECT_LT((centroid - camera_.Project(p_C)).norm(), 1.0);
    EXPECT_LT((centroid - SphereImageCentre(camera_, p_C, radius)).norm(), 0.2)
        << "centroid " << centroid.transpose() << ", ellipse centre "
        << SphereImageCentre(camera_, p_C, radius).transpose();
  }
}

// (2) The two images agree, and the sphere is lit: albedo * (ambient + diffuse * n.l).
TEST_F(RendererTest, IdsAndColoursAgreeAndTheSphereIsLit) {
  Material blue;
  blue.rgb = {0.2f, 0.6f, 0.9f};
  const int sphere = renderer_->AddMesh(MakeSphere(0.1f, 96, 48), blue);
  Light light;
  light.direction_W = {1, 0, 1};  // travels right and away: lights the left, front side
  RenderInCameraFrame({{sphere, Translation(0, 0, 0.6), 7}}, light);
  const cv::Vec3b background = renderer_->background_rgb();
  int sphere_pixels = 0;
  double left_sum = 0, right_sum = 0;
  int green_min = 255, green_max = 0;
  for (int row = 0; row < rgb_.rows; ++row) {
    for (int col = 0; col < rgb_.cols; ++col) {
      const uint16_t id = ids_.at<uint16_t>(row, col);
      const cv::Vec3b colour = rgb_.at<cv::Vec3b>(row, col);
      ASSERT_TRUE(id == 0 || id == 7) << id;
      if (id == 0) {
        ASSERT_EQ(colour, background) << "at column " << col << ", row " << row;
        continue;
      }
      ++sphere_pixels;
      ASSERT_NE(colour, background);
      (col < camera_.cx ? left_sum : right_sum) += colour[1];
      green_min = std::min<int>(green_min, colour[1]);
      green_max = std::max<int>(green_max, colour[1]);
    }
  }
  ASSERT_GT(sphere_pixels, 1000);
  EXPECT_GT(left_sum, 1.5 * right_sum);
  EXPECT_NEAR(green_max, 0.6 * 255, 1.5);                // n = l: ambient + diffuse = 1
  EXPECT_NEAR(green_min, 0.6 * 0.35 * 255, 1.5);         // facing away: ambient only
  const cv::Vec3b centre = rgb_.at<cv::Vec3b>(120, 160);  // n = -z, n.l = cos 45 deg
  const double shade = 0.35 + 0.65 * std::sqrt(0.5);
  EXPECT_NEAR(centre[0], 0.2 * shade * 255, 1.5);
  EXPECT_NEAR(centre[1], 0.6 * shade * 255, 1.5);
  EXPECT_NEAR(centre[2], 0.9 * shade * 255, 1.5);

  renderer_->set_background_rgb({10, 20, 30});
  RenderInCameraFrame({{sphere, Translation(0, 0, 0.6), 7}}, light);
  EXPECT_EQ(rgb_.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 20, 30));
}

// A 64 x 64 texture of four coloured quadrants.
cv::Mat QuadrantTexture() {
  cv::Mat texture(64, 64, CV_8UC3);
  texture(cv::Rect(0, 0, 32, 32)).setTo(cv::Vec3b(255, 0, 0));     // top left: red
  texture(cv::Rect(32, 0, 32, 32)).setTo(cv::Vec3b(0, 255, 0));    // top right: green
  texture(cv::Rect(0, 32, 32, 32)).setTo(cv::Vec3b(0, 0, 255));    // bottom left: blue
  texture(cv::Rect(32, 32, 32, 32)).setTo(cv::Vec3b(255, 255, 0));  // bottom right: yellow
  return texture;
}

// Optical frame looking along -x of the world from +x, world +z up in the image: image
// right is world +y.
Eigen::Isometry3d LookingAlongMinusX(double x) {
  Eigen::Matrix3d R_WorldCamera;
  R_WorldCamera.col(0) = Eigen::Vector3d::UnitY();   // x_C: right
  R_WorldCamera.col(1) = -Eigen::Vector3d::UnitZ();  // y_C: down
  R_WorldCamera.col(2) = -Eigen::Vector3d::UnitX();  // z_C: forward
  Eigen::Isometry3d X_WorldCamera = Translation(x, 0, 0);
  X_WorldCamera.linear() = R_WorldCamera;
  return X_WorldCamera;
}

Light Unlit() {  // colour = albedo exactly
  Light light;
  light.ambient = 1;
  light.diffuse = 0;
  return light;
}

// (3) A textured box shows its texture, the right way up and not mirrored (MakeBox: on the
// +x face u grows towards +y, v towards -z).
TEST_F(RendererTest, TexturedBoxFaceShowsItsTextureUpright) {
  Material textured;
  textured.rgb = {1, 1, 1};
  textured.texture = QuadrantTexture();
  const int box = renderer_->AddMesh(MakeBox({0.1f, 0.1f, 0.1f}), textured);
  renderer_->Render(camera_, LookingAlongMinusX(0.5), {{box, Translation(0, 0, 0), 3}},
                    Unlit(), &rgb_, &ids_);
  const int face_px = static_cast<int>(camera_.fx * 0.1 / 0.4);  // face half-width
  ASSERT_GT(face_px, 30);
  const int c = 160, r = 120, d = face_px / 2;
  EXPECT_EQ(rgb_.at<cv::Vec3b>(r - d, c - d), cv::Vec3b(255, 0, 0));
  EXPECT_EQ(rgb_.at<cv::Vec3b>(r - d, c + d), cv::Vec3b(0, 255, 0));
  EXPECT_EQ(rgb_.at<cv::Vec3b>(r + d, c - d), cv::Vec3b(0, 0, 255));
  EXPECT_EQ(rgb_.at<cv::Vec3b>(r + d, c + d), cv::Vec3b(255, 255, 0));
  EXPECT_EQ(ids_.at<uint16_t>(r - d, c - d), 3);
  EXPECT_EQ(ids_.at<uint16_t>(r, c + face_px + 3), 0);
}

// The ellipsoid's texture centre column faces +x (a face photo goes there), its outer
// quarters -x.
TEST_F(RendererTest, EllipsoidWearsTheTextureCentreOnPlusX) {
  Material head;
  head.rgb = {1, 1, 1};
  head.texture = cv::Mat(16, 64, CV_8UC3, cv::Vec3b(0, 0, 255));
  head.texture(cv::Rect(16, 0, 32, 16)).setTo(cv::Vec3b(255, 0, 0));
  const int ellipsoid = renderer_->AddMesh(MakeEllipsoid({0.09f, 0.075f, 0.12f}), head);
  const std::vector<Instance> scene = {{ellipsoid, Translation(0, 0, 0), 1}};
  renderer_->Render(camera_, LookingAlongMinusX(0.6), scene, Unlit(), &rgb_, &ids_);
  EXPECT_EQ(rgb_.at<cv::Vec3b>(120, 160), cv::Vec3b(255, 0, 0));
  const Eigen::Isometry3d from_behind =
      Eigen::Isometry3d(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ())) *
      LookingAlongMinusX(0.6);
  renderer_->Render(camera_, from_behind, scene, Unlit(), &rgb_, &ids_);
  EXPECT_EQ(rgb_.at<cv::Vec3b>(120, 160), cv::Vec3b(0, 0, 255));
}

// (4) Depth: the nearer object hides the farther one in both images, whatever the order.
TEST_F(RendererTest, NearerObjectOccludesFartherOneInBothImages) {
  Material red, green;
  red.rgb = {1, 0, 0};
  green.rgb = {0, 1, 0};
  const int sphere = renderer_->AddMesh(MakeSphere(0.05f), red);
  const int box = renderer_->AddMesh(MakeBox({0.2f, 0.2f, 0.01f}), green);
  const Instance near{sphere, Translation(0, 0, 0.5), 1};
  const Instance far{box, Translation(0, 0, 1.0), 2};
  for (const auto& scene : {std::vector<Instance>{near, far}, std::vector<Instance>{far, near}}) {
    RenderInCameraFrame(scene, Unlit());
    EXPECT_EQ(ids_.at<uint16_t>(120, 160), 1);
    EXPECT_EQ(rgb_.at<cv::Vec3b>(120, 160), cv::Vec3b(255, 0, 0));
    EXPECT_EQ(ids_.at<uint16_t>(120, 160 + 40), 2);  // beside the sphere, on the box
    EXPECT_EQ(rgb_.at<cv::Vec3b>(120, 160 + 40), cv::Vec3b(0, 255, 0));
  }
  const Instance hidden{sphere, Translation(0, 0, 1.5), 1};
  RenderInCameraFrame({hidden, far}, Unlit());
  EXPECT_EQ(cv::countNonZero(ids_ == 1), 0);
  EXPECT_EQ(cv::countNonZero(ids_ == 2), cv::countNonZero(ids_));
}

// (5) Orientation: negative y (up) in the optical frame is the top of the image, positive x
// its right; row 0 is the top.
TEST_F(RendererTest, ImageRowZeroIsTheTop) {
  const int sphere = renderer_->AddMesh(MakeSphere(0.03f), Material{});
  RenderInCameraFrame({{sphere, Translation(0, -0.15, 0.8), 1},
                       {sphere, Translation(0.2, 0, 0.8), 2}},
                      Light{});
  int count = 0;
  const Eigen::Vector2d above = MaskCentroid(ids_, 1, &count);
  ASSERT_GT(count, 50);
  cv::Rect box = cv::boundingRect(ids_ == 1);
  EXPECT_LT(box.y + box.height - 1, camera_.cy);
  EXPECT_NEAR(above.x(), camera_.cx, 0.05);
  EXPECT_NEAR(above.y(), camera_.cy - camera_.fy * 0.15 / 0.8, 0.5);
  box = cv::boundingRect(ids_ == 2);
  EXPECT_GT(box.x, camera_.cx);
  EXPECT_NEAR(MaskCentroid(ids_, 2, &count).y(), camera_.cy, 0.05);
}

// Back-face culling keeps the faces towards the camera: lit head-on, with no ambient light,
// the centre of every shape seen along each axis is at full albedo (the far side would be
// black).
TEST_F(RendererTest, EveryShapeShowsItsOutsideFromEveryAxis) {
  Material white;
  white.rgb = {1, 1, 1};
  const int shapes[] = {renderer_->AddMesh(MakeBox({0.1f, 0.1f, 0.1f}), white),
                        renderer_->AddMesh(MakeSphere(0.1f), white),
                        renderer_->AddMesh(MakeCylinder(0.1f, 0.2f), white),
                        renderer_->AddMesh(MakeEllipsoid({0.1f, 0.08f, 0.12f}), white)};
  Light head_on;
  head_on.ambient = 0;
  head_on.diffuse = 1;
  head_on.direction_W = {0, 0, 1};  // along the optical axis
  const Eigen::AngleAxisd views[] = {
      {0, Eigen::Vector3d::UnitX()},        {std::numbers::pi, Eigen::Vector3d::UnitX()},
      {std::numbers::pi / 2, Eigen::Vector3d::UnitX()}, {-std::numbers::pi / 2, Eigen::Vector3d::UnitX()},
      {std::numbers::pi / 2, Eigen::Vector3d::UnitY()}, {-std::numbers::pi / 2, Eigen::Vector3d::UnitY()}};
  for (const int shape : shapes) {
    for (const Eigen::AngleAxisd& view : views) {
      SCOPED_TRACE(::testing::Message() << "shape " << shape << ", view " << view.angle()
                                        << " about " << view.axis().transpose());
      RenderInCameraFrame({{shape, Translation(0, 0, 0.6) * view, 5}}, head_on);
      EXPECT_EQ(ids_.at<uint16_t>(120, 160), 5);
      const cv::Vec3b centre = rgb_.at<cv::Vec3b>(120, 160);
      EXPECT_GE(centre[0], 250);
      EXPECT_EQ(centre[0], centre[2]);
    }
  }
}

TEST_F(RendererTest, BadArgumentsThrowWithTheReason) {
  const int sphere = renderer_->AddMesh(MakeSphere(0.1f), Material{});
  try {
    RenderInCameraFrame({{sphere, Translation(0, 0, 1), 1}, {sphere + 4, Translation(0, 0, 1), 2}},
                        Light{});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "gazed::render::Renderer::Render: scene[1].mesh = 4 is not a mesh "
                           "handle (1 meshes added)");
  }
  CameraModel wide = camera_;
  wide.near_m = 0;
  EXPECT_THROW(renderer_->Render(wide, Eigen::Isometry3d::Identity(), {}, Light{}, &rgb_, nullptr), std::invalid_argument);
  EXPECT_THROW(renderer_->Render(camera_, Eigen::Isometry3d::Identity(), {}, Light{}, nullptr, nullptr),
               std::invalid_argument);
  Material grey_texture;
  grey_texture.texture = cv::Mat(8, 8, CV_8UC1, cv::Scalar(0));
  try {
    renderer_->AddMesh(MakeBox({1, 1, 1}), grey_texture);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "gazed::render::Renderer::AddMesh: the texture must be CV_8UC3 "
                           "(RGB), got type 0 with 1 channels");
  }
  Mesh no_uvs = MakeBox({1, 1, 1});
  no_uvs.uvs.clear();
  grey_texture.texture = cv::Mat(8, 8, CV_8UC3, cv::Scalar(0));
  EXPECT_THROW(renderer_->AddMesh(no_uvs, grey_texture), std::invalid_argument);
  EXPECT_EQ(renderer_->mesh_count(), 1);
}

// Outputs are resized to the camera and may be left out.
TEST_F(RendererTest, OutputsFollowTheCameraSize) {
  const int sphere = renderer_->AddMesh(MakeSphere(0.1f), Material{});
  const CameraModel vga = CameraModel::FromFieldOfView(640, 480, 1.0);
  renderer_->Render(vga, Eigen::Isometry3d::Identity(), {{sphere, Translation(0, 0, 1), 9}}, Light{}, &rgb_, nullptr);
  EXPECT_EQ(rgb_.size(), cv::Size(640, 480));
  EXPECT_EQ(rgb_.type(), CV_8UC3);
  renderer_->Render(camera_, Eigen::Isometry3d::Identity(), {{sphere, Translation(0, 0, 1), 9}}, Light{}, nullptr, &ids_);
  EXPECT_EQ(ids_.size(), cv::Size(320, 240));
  EXPECT_EQ(ids_.type(), CV_16UC1);
  EXPECT_EQ(ids_.at<uint16_t>(120, 160), 9);
}

// Renderers are independent: two at once, one outliving the other, each handed to another
// thread in turn.
TEST_F(RendererTest, RenderersShareNothingAndMoveBetweenThreads) {
  auto other = Renderer::Create();
  const int sphere = other->AddMesh(MakeSphere(0.1f), Material{});
  renderer_->AddMesh(MakeBox({0.1f, 0.1f, 0.1f}), Material{});
  renderer_.reset();  // the other keeps its context and meshes
  const std::vector<Instance> scene = {{sphere, Translation(0, 0, 1), 4}};
  std::thread worker([&] {
    other->Render(camera_, Eigen::Isometry3d::Identity(), scene, Light{}, &rgb_, &ids_);
  });
  worker.join();
  EXPECT_EQ(ids_.at<uint16_t>(120, 160), 4);
  ids_.setTo(0);
  other->Render(camera_, Eigen::Isometry3d::Identity(), scene, Light{}, nullptr, &ids_);
  EXPECT_EQ(ids_.at<uint16_t>(120, 160), 4);
}

}  // namespace
}  // namespace gazed::render
