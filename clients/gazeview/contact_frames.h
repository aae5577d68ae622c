#pragma once

#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <utility>

namespace gazeview {

/// The left eye's recent encoded frames by stamp, so a poke's mask can be shown on the
/// frame of its contact: a mask arrives seconds after the frame it was cut from.
/// Thread-safe.
class ContactFrames {
 public:
  /// Keeps frames whose stamp is within `span_ns` of the newest.
  explicit ContactFrames(int64_t span_ns) : span_ns_(span_ns) {}

  void Add(int64_t stamp_ns, std::string image) {
    std::lock_guard<std::mutex> lock(mutex_);
    frames_.emplace_back(stamp_ns, std::move(image));
    while (!frames_.empty() && frames_.front().first < stamp_ns - span_ns_) frames_.pop_front();
  }

  /// The frame whose stamp is nearest `stamp_ns` and its stamp; {0, ""} when none is kept.
  std::pair<int64_t, std::string> Nearest(int64_t stamp_ns) const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::pair<int64_t, std::string> best{0, ""};
    int64_t best_gap = INT64_MAX;
    for (const auto& [stamp, image] : frames_) {
      const int64_t gap = stamp > stamp_ns ? stamp - stamp_ns : stamp_ns - stamp;
      if (gap < best_gap) best_gap = gap, best = {stamp, image};
    }
    return best;
  }

 private:
  int64_t span_ns_;
  mutable std::mutex mutex_;
  std::deque<std::pair<int64_t, std::string>> frames_;
};

}  // namespace gazeview
