#include "service/camera/camera_options.h"

#include <sstream>

namespace gazed {

const char* CameraSourceName(CameraSource source) {
  switch (source) {
    case CameraSource::kSim: return "sim";
    case CameraSource::kRemote: return "remote";
    case CameraSource::kTestScene: return "test_scene";
    case CameraSource::kVideo: return "video";
  }
  return "?";
}

std::optional<CameraSource> ParseCameraSource(std::string_view name) {
  for (CameraSource s : {CameraSource::kSim, CameraSource::kRemote, CameraSource::kTestScene, CameraSource::kVideo})
    if (name == CameraSourceName(s)) return s;
  return std::nullopt;
}

bool CameraOptions::IsValid(std::string* error) const {
  std::ostringstream out;
  if (width < 16 || width > 4096) out << "camera.width " << width << " is not in [16, 4096]; ";
  if (height < 16 || height > 4096) out << "camera.height " << height << " is not in [16, 4096]; ";
  if (!(rate_hz > 0 && rate_hz <= 1000)) out << "camera.rate_hz " << rate_hz << " is not in (0, 1000]; ";
  if (!(fov_deg > 0 && fov_deg <= 170)) out << "camera.fov_deg " << fov_deg << " is not in (0, 170]; ";
  if (name.empty() || name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
    out << "camera.name '" << name << "' is not a name of lower-case letters, digits and _; ";
  if (source == CameraSource::kVideo && video_path.empty())
    out << "camera.source = video needs camera.video_path (a video file to play); ";
  std::string text = out.str();
  if (text.empty()) return true;
  if (error != nullptr) *error = text.substr(0, text.size() - 2);
  return false;
}

}  // namespace gazed
