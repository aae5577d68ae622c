#include "robot_sim/render/camera_model.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace gazed::render {

CameraModel CameraModel::FromFieldOfView(int width, int height,
                                         double horizontal_fov_rad) {
  if (width < 1 || height < 1 || !(horizontal_fov_rad > 0) ||
      !(horizontal_fov_rad < std::numbers::pi)) {
    std::ostringstream why;
    why << "gazed::render::CameraModel::FromFieldOfView: need width, height >= 1 and a "
           "horizontal field of view in (0, pi) radians; got "
        << width << " x " << height << ", " << horizontal_fov_rad << " rad";
    throw std::invalid_argument(why.str());
  }
  CameraModel camera;
  camera.width = width;
  camera.height = height;
  camera.fx = width / (2 * std::tan(horizontal_fov_rad / 2));
  camera.fy = camera.fx;
  camera.cx = (width - 1) / 2.0;
  camera.cy = (height - 1) / 2.0;
  return camera;
}

Eigen::Vector2d CameraModel::Project(const Eigen::Vector3d& p_C) const {
  return {fx * p_C.x() / p_C.z() + cx, fy * p_C.y() / p_C.z() + cy};
}

bool CameraModel::IsValid(std::string* error) const {
  std::ostringstream why;
  if (width < 1 || height < 1) {
    why << "image size " << width << " x " << height << " must be at least 1 x 1";
  } else if (!(fx > 0) || !(fy > 0) || !std::isfinite(fx) || !std::isfinite(fy)) {
    why << "focal lengths fx = " << fx << ", fy = " << fy << " must be finite and > 0";
  } else if (!std::isfinite(cx) || !std::isfinite(cy)) {
    why << "principal point (" << cx << ", " << cy << ") must be finite";
  } else if (!(near_m > 0) || !(far_m > near_m) || !std::isfinite(far_m)) {
    why << "clipping distances near_m = " << near_m << ", far_m = " << far_m
        << " must satisfy 0 < near_m < far_m < inf";
  }
  const std::string text = why.str();
  if (error != nullptr) *error = text;
  return text.empty();
}

}  // namespace gazed::render
