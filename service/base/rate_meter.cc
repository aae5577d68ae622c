#include "service/base/rate_meter.h"

namespace gazed {

void RateMeter::Record(int64_t time_ns) {
  times_ns_.push_back(time_ns);
  Expire(time_ns);
}

double RateMeter::RateHz(int64_t now_ns) {
  Expire(now_ns);
  return static_cast<double>(times_ns_.size()) * 1e9 / static_cast<double>(window_ns_);
}

void RateMeter::Expire(int64_t now_ns) {
  while (!times_ns_.empty() && times_ns_.front() <= now_ns - window_ns_) times_ns_.pop_front();
}

}  // namespace gazed
