#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "rate_meter.h"

namespace gazed {

/// State of one module of the service, as reported by GetStatus and the heartbeat.
enum class ModuleState { kStarting, kRunning, kStopped, kFailed };

struct ModuleReport {
  std::string name;
  ModuleState state = ModuleState::kStarting;
  std::string detail;  ///< what it runs on, or why it failed
};

/// Where the frames come from and where they go.
struct CameraReport {
  std::string source;  ///< FrameSource::description()
  int width = 0, height = 0;
  double target_rate_hz = 0;
  std::string topic, frame_id;
};

/// A consistent copy of the board.
struct StatusSnapshot {
  std::chrono::system_clock::time_point start_time;
  std::chrono::nanoseconds uptime{0};
  double frame_rate_hz = 0;  ///< frames in the last second
  uint64_t frames_processed = 0;
  std::vector<ModuleReport> modules;  ///< sorted by name
  std::string robot_source = "none";
  CameraReport camera;
  int dds_domain = 0;
};

/// What the service is doing, written by its modules and read by the gRPC handlers and
/// the heartbeat. Thread-safe: every method may be called from any thread.
class StatusBoard {
 public:
  StatusBoard(CameraReport camera, int dds_domain);

  void SetModule(const std::string& name, ModuleState state, const std::string& detail);

  /// Counts one frame that went through the frame loop.
  void RecordFrame();

  StatusSnapshot Snapshot() const;

 private:
  const std::chrono::system_clock::time_point start_time_;
  const std::chrono::steady_clock::time_point start_steady_;
  const CameraReport camera_;
  const int dds_domain_;

  mutable std::mutex mutex_;
  std::map<std::string, ModuleReport> modules_;
  uint64_t frames_processed_ = 0;
  mutable RateMeter frame_rate_;
};

}  // namespace gazed
