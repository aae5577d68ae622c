#include "service/stages/camera_pinhole.h"

#include <cmath>

#include "common/units.h"

namespace gazed {

tracking::Pinhole PinholeOf(const CameraOptions& camera, cv::Size size) {
  tracking::Pinhole pinhole;
  pinhole.width = size.width;
  pinhole.height = size.height;
  pinhole.fx = pinhole.fy = 0.5 * size.width / std::tan(0.5 * Rad(camera.fov_deg));
  pinhole.cx = 0.5 * (size.width - 1);
  pinhole.cy = 0.5 * (size.height - 1);
  return pinhole;
}

}  // namespace gazed
