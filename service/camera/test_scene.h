#pragma once

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace gazed {

/// A generated scene for running the pipeline without a robot: a textured table-top
/// background with a red disc sliding left and right, a green square circling, a blue bar
/// turning and a yellow ball bouncing. A pure function of time, so it is deterministic.
class TestScene {
 public:
  /// @pre size.width, size.height >= 16.
  explicit TestScene(cv::Size size);

  /// The scene at `t_seconds` since the start, CV_8UC3 in RGB order.
  cv::Mat Render(double t_seconds) const;

  cv::Size size() const { return background_.size(); }

 private:
  cv::Mat background_;  // RGB, rendered once
};

}  // namespace gazed
