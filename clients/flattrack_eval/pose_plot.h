#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace gazed::flattrack_eval {

/// One line of a plot: values per frame, a colour (BGR) and a legend label.
struct Series {
  std::string label;
  cv::Scalar colour;
  std::vector<double> values;  ///< NaN: no value at that frame
  bool dots = false;           ///< marks at each value instead of a line
};

/// A panel per axis (yaw, pitch, roll), stacked: each series drawn against the frame
/// index, a shared legend, axes labelled in degrees. White background, `width` px wide.
cv::Mat PlotPoseAxes(const std::string& title, const std::vector<std::vector<Series>>& panels,
                     const std::vector<std::string>& panel_names, int width = 900);

}  // namespace gazed::flattrack_eval
