#pragma once

#include <functional>
#include <memory>
#include <thread>
#include <vector>

#include "service/base/status_board.h"
#include "service/camera/frame_source.h"

namespace gazed {

/// The camera-rate loop (DESIGN.md, "one frame"): takes each frame from the source and
/// hands it to every sink in order, on its own thread. Perception modules join as sinks.
class FrameLoop {
 public:
  /// Called on the loop thread for every frame; must not block for long.
  using Sink = std::function<void(const Frame&)>;

  /// Reports itself on `board` as module `name` ("camera", "left_eye"), counting frames
  /// for camera `camera_index`. `board` must outlive the loop.
  FrameLoop(std::string name, size_t camera_index, std::unique_ptr<FrameSource> source,
            StatusBoard& board, std::vector<Sink> sinks);
  ~FrameLoop();  // stops and joins

  /// Starts the loop thread. Call once.
  void Start();
  /// Stops the loop and waits for it; frames in flight finish first. Idempotent.
  void Stop();

 private:
  void Run(const std::stop_token& stop);

  std::string name_;
  size_t camera_index_;
  std::unique_ptr<FrameSource> source_;
  StatusBoard& board_;
  std::vector<Sink> sinks_;
  std::jthread thread_;
};

}  // namespace gazed
