#pragma once

#include <string>

#include <Eigen/Core>

namespace gazed::render {

/// A pinhole camera without distortion, in OpenCV's and ROS's conventions.
///
/// Frames: the camera's optical frame C has x right, y down and z forward (along the
/// optical axis), as OpenCV and ROS `*_optical_frame`. A point p_C = (x, y, z), z > 0,
/// projects to pixel coordinates
///
///     u = fx * x / z + cx,    v = fy * y / z + cy,
///
/// where integer (u, v) is the centre of the pixel in column u, row v (row 0 at the top):
/// pixel (c, r) covers [c - 0.5, c + 0.5) x [r - 0.5, r + 0.5). This is the convention of
/// cv::projectPoints and of sensor_msgs/CameraInfo's K, so a centred principal point is
/// cx = (width - 1) / 2, cy = (height - 1) / 2. The defaults are, to 0.1 px,
/// FromFieldOfView(320, 240, 60 degrees).
struct CameraModel {
  /// Image size, pixels; each in [1, the GL implementation's renderbuffer limit].
  int width = 320;
  int height = 240;
  /// Focal lengths, pixels; > 0.
  double fx = 277.1;
  double fy = 277.1;
  /// Principal point, pixels, in the convention above.
  double cx = 159.5;
  double cy = 119.5;
  /// Clipping distances along z, metres; 0 < near_m < far_m. Anything nearer than near_m
  /// or farther than far_m is not drawn.
  double near_m = 0.02;
  double far_m = 20;

  /// The camera of `width` x `height` pixels with square pixels, the principal point at the
  /// image centre and a horizontal field of view `horizontal_fov_rad` in (0, pi) radians
  /// edge to edge: fx = fy = width / (2 tan(fov / 2)).
  /// @throws std::invalid_argument for a size < 1 or a field of view outside (0, pi).
  static CameraModel FromFieldOfView(int width, int height, double horizontal_fov_rad);

  /// Pixel coordinates (u, v) of `p_C` (optical frame, metres, z > 0) by the formula above.
  Eigen::Vector2d Project(const Eigen::Vector3d& p_C) const;

  /// True if every field is in range; else false with the offending values in `error`.
  bool IsValid(std::string* error) const;
};

}  // namespace gazed::render
