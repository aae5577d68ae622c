// Off-screen rendering cost of gazed_render: a table-top scene of six meshes (two of them
// textured) seen by a camera that sways a little every frame, colour and ids read back.
// Prints the time to the first frame (context, shader compile, upload, first draw), then
// mean and median milliseconds per frame at 320x240 and at 640x480.
//
//   render_bench [--frames N]
//
// Mesa's shader cache goes to the build tree unless MESA_SHADER_CACHE_DIR is set.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "robot_sim/render/renderer.h"

namespace {

using Clock = std::chrono::steady_clock;
using gazed::render::CameraModel;
using gazed::render::Instance;
using gazed::render::Material;

double MillisecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

cv::Mat Checkerboard(int size, int squares) {
  cv::Mat texture(size, size, CV_8UC3);
  for (int row = 0; row < size; ++row) {
    for (int col = 0; col < size; ++col) {
      const bool dark = ((row * squares / size) + (col * squares / size)) % 2 == 0;
      texture.at<cv::Vec3b>(row, col) = dark ? cv::Vec3b(40, 40, 160) : cv::Vec3b(230, 220, 90);
    }
  }
  return texture;
}

cv::Mat SkinGradient(int width, int height) {
  cv::Mat texture(height, width, CV_8UC3);
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const auto shade = static_cast<uchar>(150 + 80 * row / height);
      texture.at<cv::Vec3b>(row, col) = cv::Vec3b(shade, static_cast<uchar>(shade * 3 / 4),
                                                  static_cast<uchar>(col * 255 / width / 2));
    }
  }
  return texture;
}

Eigen::Isometry3d Pose(double x, double y, double z, double yaw = 0) {
  return Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
}

// Camera at (-0.9, 0, 0.5) + a small sway, looking along world +x and down 25 degrees.
Eigen::Isometry3d CameraPose(int frame) {
  const double sway = 0.05 * std::sin(frame * 0.05);
  Eigen::Matrix3d R_WorldLevel;  // optical axes for a level camera looking along +x
  R_WorldLevel.col(0) = -Eigen::Vector3d::UnitY();
  R_WorldLevel.col(1) = -Eigen::Vector3d::UnitZ();
  R_WorldLevel.col(2) = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d X_WorldCamera = Pose(-0.9, sway, 0.5, sway);
  X_WorldCamera.linear() = X_WorldCamera.linear() * R_WorldLevel *
                           Eigen::AngleAxisd(-0.44, Eigen::Vector3d::UnitX()).matrix();
  return X_WorldCamera;
}

struct Figures {
  double mean_ms, median_ms, max_ms;
};

Figures Measure(gazed::render::Renderer& renderer, const CameraModel& camera,
                const std::vector<Instance>& scene, int frames) {
  cv::Mat rgb, ids;
  renderer.Render(camera, CameraPose(0), scene, {}, &rgb, &ids);  // allocates at this size
  std::vector<double> samples;
  for (int frame = 0; frame < frames; ++frame) {
    const auto start = Clock::now();
    renderer.Render(camera, CameraPose(frame), scene, {}, &rgb, &ids);
    samples.push_back(MillisecondsSince(start));
  }
  std::sort(samples.begin(), samples.end());
  const double mean = std::accumulate(samples.begin(), samples.end(), 0.0) / frames;
  return {mean, samples[samples.size() / 2], samples.back()};
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 300;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::string(argv[i]) == "--frames") frames = std::max(1, std::atoi(argv[i + 1]));
  }
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, /*overwrite=*/0);

  const auto start = Clock::now();
  auto renderer = gazed::render::Renderer::Create();
  const double create_ms = MillisecondsSince(start);
  Material wood{{0.55f, 0.4f, 0.25f}, {}};
  Material checked{{1, 1, 1}, Checkerboard(256, 8)};
  Material skin{{1, 1, 1}, SkinGradient(256, 256)};
  Material red{{0.8f, 0.15f, 0.1f}, {}};
  Material steel{{0.6f, 0.62f, 0.65f}, {}};
  Material green{{0.2f, 0.7f, 0.3f}, {}};
  using namespace gazed::render;
  const auto upload_start = Clock::now();
  const std::vector<Instance> scene = {
      {renderer->AddMesh(MakeBox({0.5f, 0.8f, 0.02f}), wood), Pose(0.3, 0, 0), 1},
      {renderer->AddMesh(MakeBox({0.05f, 0.05f, 0.05f}), checked), Pose(0.1, -0.15, 0.07, 0.5), 2},
      {renderer->AddMesh(MakeSphere(0.04f), red), Pose(0.2, 0.1, 0.06), 3},
      {renderer->AddMesh(MakeCylinder(0.03f, 0.12f), steel), Pose(0.35, -0.3, 0.08), 4},
      {renderer->AddMesh(MakeEllipsoid({0.09f, 0.075f, 0.12f}), skin),
       Pose(0.9, 0.2, 0.45, std::numbers::pi), 5},
      {renderer->AddMesh(MakeSphere(0.025f), green), Pose(0.0, 0.25, 0.045), 6}};
  const double upload_ms = MillisecondsSince(upload_start);
  cv::Mat rgb, ids;
  const CameraModel qvga = CameraModel::FromFieldOfView(320, 240, 1.0);
  const auto draw_start = Clock::now();
  renderer->Render(qvga, CameraPose(0), scene, {}, &rgb, &ids);
  const double draw_ms = MillisecondsSince(draw_start);
  const double first_frame_ms = MillisecondsSince(start);

  std::printf("gazed_render: %s\n", renderer->gl_description().c_str());
  std::printf("  first frame %.1f ms: create %.1f ms, upload 6 meshes %.1f ms, first draw "
              "%.1f ms\n", first_frame_ms, create_ms, upload_ms, draw_ms);
  for (const CameraModel& camera : {qvga, CameraModel::FromFieldOfView(640, 480, 1.0)}) {
    const Figures f = Measure(*renderer, camera, scene, frames);
    std::printf("  %dx%d, %d frames, rgb + ids: mean %.3f ms, median %.3f ms, max %.3f ms\n",
                camera.width, camera.height, frames, f.mean_ms, f.median_ms, f.max_ms);
  }
  return 0;
}
