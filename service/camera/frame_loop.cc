#include "service/camera/frame_loop.h"

#include <utility>

#include "service/base/log.h"

namespace gazed {

FrameLoop::FrameLoop(std::string name, size_t camera_index, std::unique_ptr<FrameSource> source,
                     StatusBoard& board, std::vector<Sink> sinks)
    : name_(std::move(name)),
      camera_index_(camera_index),
      source_(std::move(source)),
      board_(board),
      sinks_(std::move(sinks)) {
  board_.SetModule(name_, ModuleState::kStarting, source_->description());
}

FrameLoop::~FrameLoop() { Stop(); }

void FrameLoop::Start() {
  thread_ = std::jthread([this](std::stop_token stop) { Run(stop); });
}

void FrameLoop::Stop() {
  if (!thread_.joinable()) return;
  thread_.request_stop();
  thread_.join();
  board_.SetModule(name_, ModuleState::kStopped, source_->description());
}

void FrameLoop::Run(const std::stop_token& stop) {
  const cv::Size size = source_->size();
  board_.SetModule(name_, ModuleState::kRunning,
                   source_->description() + " " + std::to_string(size.width) + "x" +
                       std::to_string(size.height));
  while (auto frame = source_->Next(stop)) {
    for (const auto& sink : sinks_) sink(*frame);
    board_.RecordFrame(camera_index_);
  }
  if (!stop.stop_requested()) {
    GAZED_LOG(Info) << name_ << ": end of stream from " << source_->description();
    board_.SetModule(name_, ModuleState::kStopped, source_->description() + ": end of stream");
  }
}

}  // namespace gazed
