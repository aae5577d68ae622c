#include "status_board.h"

#include <utility>

namespace gazed {
namespace {

int64_t SteadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

StatusBoard::StatusBoard(CameraReport camera, int dds_domain)
    : start_time_(std::chrono::system_clock::now()),
      start_steady_(std::chrono::steady_clock::now()),
      camera_(std::move(camera)),
      dds_domain_(dds_domain) {}

void StatusBoard::SetModule(const std::string& name, ModuleState state,
                            const std::string& detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  modules_[name] = ModuleReport{name, state, detail};
}

void StatusBoard::RecordFrame() {
  std::lock_guard<std::mutex> lock(mutex_);
  ++frames_processed_;
  frame_rate_.Record(SteadyNowNs());
}

StatusSnapshot StatusBoard::Snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  StatusSnapshot snapshot;
  snapshot.start_time = start_time_;
  snapshot.uptime = std::chrono::steady_clock::now() - start_steady_;
  snapshot.frame_rate_hz = frame_rate_.RateHz(SteadyNowNs());
  snapshot.frames_processed = frames_processed_;
  for (const auto& [name, report] : modules_) snapshot.modules.push_back(report);
  snapshot.camera = camera_;
  snapshot.dds_domain = dds_domain_;
  return snapshot;
}

}  // namespace gazed
