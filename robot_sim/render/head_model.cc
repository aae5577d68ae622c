#include "robot_sim/render/head_model.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace gazed::render {
namespace {

constexpr float kPi = 3.14159265358979f;

Eigen::Vector2f Pixel(const nlohmann::json& node, const char* key) {
  const auto& v = node.at(key);
  if (!v.is_array() || v.size() != 2) throw std::runtime_error(std::string(key) + " must be [x, y] pixels");
  return {v[0].get<float>(), v[1].get<float>()};
}

/// Median colour of the photo's pixels inside `box` (clipped to the image).
cv::Vec3f MedianColour(const cv::Mat& rgb, cv::Rect box) {
  box &= cv::Rect(0, 0, rgb.cols, rgb.rows);
  if (box.area() == 0) return {128, 128, 128};
  cv::Vec3f out;
  std::vector<uchar> channel;
  for (int c = 0; c < 3; ++c) {
    channel.clear();
    for (int y = box.y; y < box.y + box.height; ++y)
      for (int x = box.x; x < box.x + box.width; ++x) channel.push_back(rgb.at<cv::Vec3b>(y, x)[c]);
    std::nth_element(channel.begin(), channel.begin() + static_cast<long>(channel.size() / 2), channel.end());
    out[c] = channel[channel.size() / 2];
  }
  return out;
}

float Smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}

}  // namespace

std::string DefaultFacesDir() {
  if (const char* dir = std::getenv("GAZED_FACES_DIR")) return dir;
  if (const char* cache = std::getenv("XDG_CACHE_HOME")) return std::string(cache) + "/gazed/faces";
  const char* home = std::getenv("HOME");
  return std::string(home ? home : ".") + "/.cache/gazed/faces";
}

std::string DefaultFaceCatalogue() { return GAZED_FACES_CATALOGUE; }

std::vector<FacePhoto> LoadFaceCatalogue(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the faces catalogue '" + path + "'");
  std::vector<FacePhoto> faces;
  std::string entry = "(top level)";
  try {
    const nlohmann::json root = nlohmann::json::parse(in);
    for (const auto& node : root.at("faces")) {
      entry = node.value("name", "(unnamed)");
      FacePhoto face;
      face.name = node.at("name").get<std::string>();
      face.file = node.at("file").get<std::string>();
      face.source = node.at("source").get<std::string>();
      face.licence = node.at("licence").get<std::string>();
      face.eye_image_left = Pixel(node, "eye_image_left");
      face.eye_image_right = Pixel(node, "eye_image_right");
      faces.push_back(face);
    }
  } catch (const std::exception& e) {
    throw std::runtime_error("faces catalogue '" + path + "', entry " + entry + ": " + e.what());
  }
  return faces;
}

FacePhoto FindFace(const std::vector<FacePhoto>& catalogue, const std::string& name, const std::string& faces_dir) {
  std::string known;
  for (const FacePhoto& face : catalogue) {
    if (face.name != name) {
      known += (known.empty() ? "" : ", ") + face.name;
      continue;
    }
    FacePhoto found = face;
    const bool fetched = std::filesystem::path(found.file).is_relative();  // else a package installs it
    if (fetched) found.file = faces_dir + "/" + found.file;
    if (!std::filesystem::exists(found.file))
      throw std::runtime_error("face '" + name + "': photo '" + found.file + "' is missing (from " + found.source +
                               (fetched ? "; scripts/fetch-faces.sh " + faces_dir + " fetches it)" : ")"));
    return found;
  }
  throw std::runtime_error("no face called '" + name + "' in the catalogue (known: " + known + ")");
}

cv::Mat MakeHeadTexture(const cv::Mat& photo_rgb, const FacePhoto& face, const HeadModel& model, cv::Size size) {
  if (photo_rgb.empty() || photo_rgb.type() != CV_8UC3)
    throw std::invalid_argument("MakeHeadTexture: the photo of '" + face.name + "' must be a non-empty CV_8UC3 RGB image");
  const Eigen::Vector2f eyes = face.eye_image_right - face.eye_image_left;
  const float eye_px = eyes.norm();
  if (eye_px < 4) throw std::invalid_argument("MakeHeadTexture: the eyes of '" + face.name + "' are not apart");
  const float px_per_m = eye_px / model.eye_separation_m;
  const Eigen::Vector2f centre = (face.eye_image_left + face.eye_image_right) / 2;
  const float cos_roll = eyes.x() / eye_px, sin_roll = eyes.y() / eye_px;  // the photo's eye line may tilt

  const auto d = static_cast<int>(eye_px);
  const cv::Vec3f hair = MedianColour(photo_rgb, {static_cast<int>(centre.x()) - d / 2,
                                                  static_cast<int>(centre.y() - 1.55f * eye_px), d, d / 3});
  const cv::Vec3f skin = MedianColour(photo_rgb, {static_cast<int>(centre.x()) - d / 2,
                                                  static_cast<int>(centre.y() + 0.35f * eye_px), d, d / 3});
  cv::Mat photo_f;
  photo_rgb.convertTo(photo_f, CV_32FC3);

  cv::Mat texture(size, CV_8UC3);
  for (int row = 0; row < size.height; ++row) {
    const float v = (static_cast<float>(row) + 0.5f) / static_cast<float>(size.height);
    const float cos_theta = 1 - 2 * v, sin_theta = std::sqrt(std::max(0.0f, 1 - cos_theta * cos_theta));
    const float z = model.radii.z() * cos_theta;
    // Head-frame offsets from the point between the eyes: across (y) and down.
    const float down_m = model.eye_height_m - z;
    const cv::Vec3f fill = hair + (skin - hair) * Smoothstep(0.02f, 0.08f, down_m);
    for (int col = 0; col < size.width; ++col) {
      const float u = (static_cast<float>(col) + 0.5f) / static_cast<float>(size.width);
      const float phi = 2 * kPi * (u - 0.5f);
      const float x = model.radii.x() * sin_theta * std::cos(phi), y = model.radii.y() * sin_theta * std::sin(phi);
      cv::Vec3f colour = fill;
      if (x > 0) {
        // Face mask: an ellipse around the face in eye-separation units, feathered.
        const float across = y / model.eye_separation_m, below = down_m / model.eye_separation_m;
        const float r = std::hypot(across / 1.05f, (below - 0.45f) / 1.45f);
        const float weight = 1 - Smoothstep(0.85f, 1.0f, r);
        if (weight > 0) {
          const float dx = y * px_per_m, dy = down_m * px_per_m;
          const cv::Point2f p(centre.x() + cos_roll * dx - sin_roll * dy, centre.y() + sin_roll * dx + cos_roll * dy);
          cv::Vec3f sample = fill;
          if (p.x >= 0 && p.y >= 0 && p.x < static_cast<float>(photo_rgb.cols - 1) &&
              p.y < static_cast<float>(photo_rgb.rows - 1)) {
            cv::Mat patch;
            cv::getRectSubPix(photo_f, {1, 1}, p, patch);
            sample = patch.at<cv::Vec3f>(0, 0);
          }
          colour = sample * weight + fill * (1 - weight);
        }
      }
      texture.at<cv::Vec3b>(row, col) = cv::Vec3b(cv::saturate_cast<uchar>(colour[0]),
                                                  cv::saturate_cast<uchar>(colour[1]),
                                                  cv::saturate_cast<uchar>(colour[2]));
    }
  }
  return texture;
}

cv::Mat LoadHeadTexture(const FacePhoto& face, const HeadModel& model) {
  const cv::Mat bgr = cv::imread(face.file, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error("cannot read the photo of '" + face.name + "': '" + face.file + "'");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return MakeHeadTexture(rgb, face, model);
}

}  // namespace gazed::render
