#pragma once

#include <memory>
#include <optional>
#include <stop_token>
#include <string>

#include <opencv2/core/types.hpp>

#include "service/base/frame.h"
#include "service/camera/camera_options.h"

namespace gazed {

/// Where camera frames come from: a generated scene, a video file, or a robot's eyes
/// (Robot::EyeSource). Next() is called from one thread only, the frame loop's.
class FrameSource {
 public:
  virtual ~FrameSource() = default;

  /// Blocks until the next frame is due and returns it; std::nullopt at the end of the
  /// stream or once `stop` is requested.
  virtual std::optional<Frame> Next(const std::stop_token& stop) = 0;

  /// What the frames show, for status: "test_scene", "video:/path/to/file.avi".
  virtual std::string description() const = 0;

  /// Size of every frame this source produces, pixels.
  virtual cv::Size size() const = 0;
};

/// Makes the source `camera.source` names: a test scene or a video (the robots make theirs).
/// @throws ConfigError if it cannot start (e.g. the video cannot be opened), saying why.
std::unique_ptr<FrameSource> CreateFrameSource(const CameraOptions& camera);

}  // namespace gazed
