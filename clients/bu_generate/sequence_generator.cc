#include "clients/bu_generate/sequence_generator.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "common/option_checks.h"
#include "common/units.h"
#include "robot_sim/render/renderer.h"

namespace gazed::bu_generate {
namespace {

/// A smooth excursion of amplitude up to `amplitude` that starts at 0: two sinusoids.
struct Excursion {
  double amplitude = 0, f1 = 0, f2 = 0;
  double At(double t) const { return amplitude * (0.8 * std::sin(2 * kPi * f1 * t) + 0.2 * std::sin(2 * kPi * f2 * t)); }
};

/// A wall of random shapes and colours (the clutter of an office behind the subject).
cv::Mat ClutterTexture(std::mt19937& rng) {
  cv::Mat wall(512, 512, CV_8UC3, cv::Scalar(180, 175, 165));
  std::uniform_int_distribution<int> pos(0, 511), extent(10, 90), colour(20, 240), kind(0, 2);
  for (int i = 0; i < 70; ++i) {
    const cv::Point p(pos(rng), pos(rng));
    const cv::Scalar c(colour(rng), colour(rng), colour(rng));
    switch (kind(rng)) {
      case 0: cv::rectangle(wall, p, p + cv::Point(extent(rng), extent(rng)), c, cv::FILLED); break;
      case 1: cv::circle(wall, p, extent(rng) / 2, c, cv::FILLED); break;
      default: cv::line(wall, p, cv::Point(pos(rng), pos(rng)), c, 3); break;
    }
  }
  return wall;
}

const SequenceOptions& Checked(const SequenceOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("sequence options: " + error);
  return options;
}

Eigen::Isometry3d Pose(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& position) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.linear() = rotation;
  x.translation() = position;
  return x;
}

}  // namespace

bool SequenceOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Positive("frames", frames);
  check.Positive("size.width", size.width);
  check.Positive("size.height", size.height);
  check.Require(horizontal_fov_deg > 0 && horizontal_fov_deg < 180, "horizontal_fov_deg", horizontal_fov_deg,
                "in (0, 180)");
  check.Positive("fps", fps);
  check.Positive("distance_m", distance_m);
  check.InRange("max_yaw_deg", max_yaw_deg, 0, 90);
  check.InRange("max_pitch_deg", max_pitch_deg, 0, 90);
  check.InRange("max_roll_deg", max_roll_deg, 0, 90);
  check.AtLeast("max_shift_m", max_shift_m, 0);
  check.Require(max_depth_change_m >= 0 && max_depth_change_m < distance_m, "max_depth_change_m", max_depth_change_m,
                "in [0, distance_m " + OptionChecks::Text(distance_m) + ")");
  check.AtLeast("noise_sigma", noise_sigma, 0);
  check.InRange("light_azimuth_deg", light_azimuth_deg, -180, 180);
  check.InRange("ambient", ambient, 0.0, 1.0);
  return check.Done(error);  // clutter: either way; seed: any
}

Eigen::Matrix3d CameraFromModel(const headpose::EulerDeg& angles) {
  // Model axes in the zero-pose head frame: +x (through the face) looks back along the
  // camera's -z, +y (the head's left) is image right, +z (up) is image up.
  Eigen::Matrix3d head_from_model;
  head_from_model << 0, 1, 0,  //
      0, 0, -1,                //
      -1, 0, 0;
  return headpose::RotationFromEuler(angles) * head_from_model;
}

std::vector<headpose::BuPoseRow> MakeTrajectory(const SequenceOptions& options) {
  const SequenceOptions& o = Checked(options);
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> major(0.75, 1.0), minor(0.1, 0.35), freq(0.12, 0.3), sign(-1, 1);
  const int dominant = static_cast<int>(o.seed % 5);  // yaw, pitch, roll, translation, all
  auto excursion = [&](int axis, double max) {
    const bool big = dominant == axis || dominant == 4;
    return Excursion{(sign(rng) < 0 ? -1 : 1) * max * (big ? major(rng) : minor(rng)), freq(rng), 2.3 * freq(rng)};
  };
  const Excursion yaw = excursion(0, o.max_yaw_deg), pitch = excursion(1, o.max_pitch_deg),
                  roll = excursion(2, o.max_roll_deg), x = excursion(3, o.max_shift_m),
                  y = excursion(3, o.max_shift_m), z = excursion(3, o.max_depth_change_m);
  std::vector<headpose::BuPoseRow> rows;
  for (int i = 0; i < o.frames; ++i) {
    const double t = i / o.fps;
    headpose::BuPoseRow row;
    row.stamp = i + 1;
    row.angles = {yaw.At(t), pitch.At(t), roll.At(t)};
    row.position = {x.At(t), y.At(t), o.distance_m + z.At(t)};
    rows.push_back(row);
  }
  return rows;
}

struct SequenceRenderer::Impl {
  SequenceOptions options;
  render::CameraModel camera;
  std::unique_ptr<render::Renderer> renderer;
  int head = -1, torso = -1, wall = -1;
  cv::RNG noise;
};

SequenceRenderer::SequenceRenderer(const SequenceOptions& options, const render::HeadModel& model,
                                   const cv::Mat& head_texture)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = Checked(options);
  m.noise = cv::RNG(options.seed * 7919u + 1u);
  m.camera = render::CameraModel::FromFieldOfView(options.size.width, options.size.height,
                                                  Rad(options.horizontal_fov_deg));
  m.renderer = render::Renderer::Create();
  std::mt19937 rng(options.seed ^ 0x9e3779b9u);
  render::Material skin;
  skin.rgb = {1, 1, 1};
  skin.texture = head_texture;
  m.head = m.renderer->AddMesh(render::MakeEllipsoid(model.radii, 64, 32), skin);
  std::uniform_real_distribution<float> shade(0.1f, 0.7f);
  render::Material shirt;
  shirt.rgb = {shade(rng), shade(rng), shade(rng)};
  m.torso = m.renderer->AddMesh(render::MakeBox({0.1f, 0.2f, 0.22f}), shirt);
  render::Material wall;
  if (!options.background_photo.empty()) {
    const cv::Mat photo = cv::imread(options.background_photo, cv::IMREAD_COLOR);
    if (photo.empty()) throw std::runtime_error("cannot read background photo '" + options.background_photo + "'");
    wall.rgb = {1, 1, 1};
    cv::cvtColor(photo, wall.texture, cv::COLOR_BGR2RGB);
  } else if (options.clutter) {
    wall.rgb = {1, 1, 1};
    wall.texture = ClutterTexture(rng);
  } else {
    wall.rgb = {0.7f, 0.68f, 0.62f};
  }
  m.wall = m.renderer->AddMesh(render::MakeBox({0.05f, 2.0f, 1.5f}), wall);
}

SequenceRenderer::~SequenceRenderer() = default;

double SequenceRenderer::focal_px() const { return impl_->camera.fx; }

cv::Mat SequenceRenderer::Render(const headpose::BuPoseRow& pose) {
  Impl& m = *impl_;
  const Eigen::Matrix3d upright = CameraFromModel({});
  const std::vector<render::Instance> scene{
      {m.head, Pose(CameraFromModel(pose.angles), pose.position), 1},
      // The torso follows the head's translation, not its rotation: the neck turns.
      {m.torso, Pose(upright, pose.position + Eigen::Vector3d(0, 0.33, 0.04)), 2},
      {m.wall, Pose(upright, Eigen::Vector3d(0, 0.2, m.options.distance_m + 1.0)), 0}};
  render::Light light;
  const double az = Rad(m.options.light_azimuth_deg);
  light.direction_W = Eigen::Vector3d(-std::sin(az), 0.6, std::cos(az));
  light.ambient = m.options.ambient;
  light.diffuse = 1 - m.options.ambient;
  cv::Mat rgb;
  m.renderer->Render(m.camera, Eigen::Isometry3d::Identity(), scene, light, &rgb, nullptr);
  if (m.options.noise_sigma > 0) {
    cv::Mat noise_bgr(rgb.size(), CV_16SC3), noise(rgb.size(), CV_16SC3);
    m.noise.fill(noise_bgr, cv::RNG::NORMAL, 0, m.options.noise_sigma);
    // Drawn in B, G, R order as the sets were first generated, so a seed still makes the same video.
    cv::mixChannels(&noise_bgr, 1, &noise, 1, std::vector<int>{0, 2, 1, 1, 2, 0}.data(), 3);
    cv::Mat noisy;
    rgb.convertTo(noisy, CV_16SC3);
    noisy += noise;
    noisy.convertTo(rgb, CV_8UC3);
  }
  return rgb;
}

void WriteSequence(const std::string& dir, const std::string& name, const SequenceOptions& options,
                   const render::HeadModel& model, const cv::Mat& head_texture,
                   const std::function<void(int)>& progress) {
  const std::vector<headpose::BuPoseRow> trajectory = MakeTrajectory(options);
  SequenceRenderer renderer(options, model, head_texture);
  const std::string video_path = dir + "/" + name + ".avi";
  cv::VideoWriter video(video_path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), options.fps,
                        options.size);
  if (!video.isOpened()) throw std::runtime_error("cannot write video '" + video_path + "'");
  for (size_t i = 0; i < trajectory.size(); ++i) {
    cv::Mat bgr;
    cv::cvtColor(renderer.Render(trajectory[i]), bgr, cv::COLOR_RGB2BGR);  // the writer takes OpenCV's order
    video.write(bgr);
    if (progress) progress(static_cast<int>(i) + 1);
  }
  video.release();
  headpose::WriteBuTruth(dir + "/" + name + ".dat", trajectory);
}

}  // namespace gazed::bu_generate
