#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace gazed {

/// Where the service's frames come from (key camera.source).
enum class CameraSource {
  kSim,        ///< the in-process simulated robot's eyes
  kRemote,     ///< the eyes of a robot served over DDS (robot-sim)
  kTestScene,  ///< generated moving shapes
  kVideo,      ///< a video file
};

const char* CameraSourceName(CameraSource source);
/// The source named `name` ("sim", "remote", "test_scene", "video"), or nullopt.
std::optional<CameraSource> ParseCameraSource(std::string_view name);

/// The camera section of the configuration (keys camera.*; their meaning and ranges are
/// documented once, in the key table of service/app/config.cc).
struct CameraOptions {
  CameraSource source = CameraSource::kSim;
  std::string video_path;
  bool loop = true;
  int width = 320, height = 240;  ///< of generated and simulated frames, px, [16, 4096]
  double rate_hz = 30;            ///< (0, 1000]
  double fov_deg = 60;            ///< horizontal, (0, 170]
  std::string name = "camera";    ///< lower-case letters, digits and _

  /// True if every field is in range and the source has what it needs; else false with
  /// the offending key and value in `error`.
  bool IsValid(std::string* error) const;
};

}  // namespace gazed
