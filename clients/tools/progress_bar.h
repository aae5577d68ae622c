#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace gazed::tools {

/// A one-line progress bar on stderr, redrawn at most 10 times a second:
/// "label [#####.....] 120/200 frames, 3.1 s left". Silent when stderr is not a terminal
/// except for the final line, so logs stay readable.
class ProgressBar {
 public:
  ProgressBar(std::string label, int total, std::string unit = "frames");
  void Update(int done);
  /// Draws the final state and ends the line.
  void Finish();

 private:
  void Draw(int done, bool final);

  std::string label_, unit_;
  int total_;
  int done_ = 0;
  bool terminal_;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace gazed::tools
