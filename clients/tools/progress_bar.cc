#include "clients/tools/progress_bar.h"

#include <algorithm>
#include <utility>
#include <unistd.h>

namespace gazed::tools {

ProgressBar::ProgressBar(std::string label, int total, std::string unit)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      total_(std::max(total, 1)),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressBar::Update(int done) {
  done_ = done;
  const auto now = std::chrono::steady_clock::now();
  if (!terminal_ || now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  Draw(done, false);
}

void ProgressBar::Finish() { Draw(done_, true); }

void ProgressBar::Draw(int done, bool final) {
  constexpr int kWidth = 30;
  const double fraction = std::clamp(static_cast<double>(done) / total_, 0.0, 1.0);
  const int filled = static_cast<int>(fraction * kWidth);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const std::string bar = std::string(static_cast<size_t>(filled), '#') + std::string(static_cast<size_t>(kWidth - filled), '.');
  if (final) {
    std::fprintf(stderr, "%s%s [%s] %d/%d %s in %.1f s\n", terminal_ ? "\r" : "", label_.c_str(), bar.c_str(), done,
                 total_, unit_.c_str(), elapsed);
  } else {
    const double left = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r%s [%s] %d/%d %s, %.1f s left  ", label_.c_str(), bar.c_str(), done, total_,
                 unit_.c_str(), left);
  }
  std::fflush(stderr);
}

}  // namespace gazed::tools
