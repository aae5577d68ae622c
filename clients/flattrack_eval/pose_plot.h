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

/// One panel: its series against the frame index, on a y axis from `lo` to `hi`, widened
/// to fit the values when `fit` is set.
struct Panel {
  std::string axis_label;  ///< what the y axis shows, with its unit: "yaw (deg)"
  std::vector<Series> series;
  double lo = -5, hi = 5;
  bool fit = true;
};

/// The panels stacked under a title and a legend (the first panel's series), sharing an
/// x axis of frames with ticks. White background, `width` px wide.
cv::Mat PlotPanels(const std::string& title, const std::vector<Panel>& panels, int width = 900);

}  // namespace gazed::flattrack_eval
