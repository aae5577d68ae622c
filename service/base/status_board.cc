#include "service/base/status_board.h"

#include <utility>

#include "service/base/demand.h"

namespace gazed {
namespace {

int64_t SteadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

StatusBoard::StatusBoard(std::vector<CameraReport> cameras, int dds_domain, std::string robot_source)
    : start_time_(std::chrono::system_clock::now()),
      start_steady_(std::chrono::steady_clock::now()),
      dds_domain_(dds_domain),
      robot_source_(std::move(robot_source)),
      cameras_(std::move(cameras)),
      frame_rates_(cameras_.size()) {
  GAZED_THROW_UNLESS(!cameras_.empty(), "no cameras");
}

void StatusBoard::SetModule(const std::string& name, ModuleState state,
                            const std::string& detail) {
  std::lock_guard<std::mutex> lock(mutex_);
  modules_[name] = ModuleReport{name, state, detail};
}

void StatusBoard::RecordFrame(size_t camera) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++cameras_.at(camera).frames;
  frame_rates_.at(camera).Record(SteadyNowNs());
}

StatusSnapshot StatusBoard::Snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  StatusSnapshot snapshot;
  snapshot.start_time = start_time_;
  snapshot.uptime = std::chrono::steady_clock::now() - start_steady_;
  snapshot.cameras = cameras_;
  for (size_t i = 0; i < cameras_.size(); ++i) {
    snapshot.cameras[i].frame_rate_hz = frame_rates_[i].RateHz(SteadyNowNs());
  }
  snapshot.frame_rate_hz = snapshot.cameras[0].frame_rate_hz;
  snapshot.frames_processed = snapshot.cameras[0].frames;
  for (const auto& [name, report] : modules_) snapshot.modules.push_back(report);
  snapshot.robot_source = robot_source_;
  snapshot.dds_domain = dds_domain_;
  return snapshot;
}

}  // namespace gazed
