#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "service/base/rate_meter.h"

namespace gazed {

/// State of one module of the service, as reported by GetStatus and the heartbeat.
enum class ModuleState { kStarting, kRunning, kStopped, kFailed };

struct ModuleReport {
  std::string name;
  ModuleState state = ModuleState::kStarting;
  std::string detail;  ///< what it runs on, or why it failed
};

/// Where a camera's frames come from and where they go.
struct CameraReport {
  std::string source;  ///< FrameSource::description()
  int width = 0, height = 0;
  double target_rate_hz = 0;
  std::string topic, frame_id;
  double frame_rate_hz = 0;  ///< measured over the last second (in snapshots)
  uint64_t frames = 0;       ///< since start (in snapshots)
};

/// A consistent copy of the board.
struct StatusSnapshot {
  std::chrono::system_clock::time_point start_time;
  std::chrono::nanoseconds uptime{0};
  double frame_rate_hz = 0;  ///< of the first camera, in the last second
  uint64_t frames_processed = 0;  ///< by the first camera
  std::vector<ModuleReport> modules;  ///< sorted by name
  std::string robot_source = "none";
  std::vector<CameraReport> cameras;
  int dds_domain = 0;
};

/// What the service is doing, written by its modules and read by the gRPC handlers and
/// the heartbeat. Thread-safe: every method may be called from any thread.
class StatusBoard {
 public:
  /// @pre cameras is not empty.
  StatusBoard(std::vector<CameraReport> cameras, int dds_domain, std::string robot_source);

  void SetModule(const std::string& name, ModuleState state, const std::string& detail);

  /// Counts one frame of camera `camera` (index into the constructor's list).
  void RecordFrame(size_t camera);

  StatusSnapshot Snapshot() const;

 private:
  const std::chrono::system_clock::time_point start_time_;
  const std::chrono::steady_clock::time_point start_steady_;
  const int dds_domain_;
  const std::string robot_source_;

  mutable std::mutex mutex_;
  std::map<std::string, ModuleReport> modules_;
  std::vector<CameraReport> cameras_;
  mutable std::vector<RateMeter> frame_rates_;
};

}  // namespace gazed
