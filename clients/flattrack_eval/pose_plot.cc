#include "flattrack_eval/pose_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace gazed::flattrack_eval {
namespace {

constexpr int kPanelHeight = 200, kLeft = 60, kRight = 20, kTop = 30, kGap = 30;

void DrawPanel(cv::Mat& image, cv::Rect area, const std::string& name, const std::vector<Series>& series) {
  double lo = -5, hi = 5;
  size_t frames = 2;
  for (const Series& s : series)
    for (double v : s.values)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v), frames = std::max(frames, s.values.size());
  const double pad = 0.08 * (hi - lo);
  lo -= pad, hi += pad;
  auto to_px = [&](size_t i, double v) {
    return cv::Point(area.x + static_cast<int>(static_cast<double>(i) * (area.width - 1) / static_cast<double>(frames - 1)),
                     area.y + static_cast<int>((hi - v) / (hi - lo) * (area.height - 1)));
  };
  cv::rectangle(image, area, cv::Scalar(160, 160, 160));
  for (double tick : {lo + pad, 0.0, hi - pad}) {
    const int y = to_px(0, tick).y;
    cv::line(image, {area.x, y}, {area.x + area.width, y}, cv::Scalar(225, 225, 225));
    char text[32];
    std::snprintf(text, sizeof text, "%.0f", tick);
    cv::putText(image, text, {4, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(60, 60, 60));
  }
  cv::putText(image, name + " (deg)", {area.x + 6, area.y + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0));
  for (const Series& s : series)
    for (size_t i = 0; i < s.values.size(); ++i) {
      if (!std::isfinite(s.values[i])) continue;
      if (s.dots) {
        cv::circle(image, to_px(i, s.values[i]), 2, s.colour, cv::FILLED);
      } else if (i > 0 && std::isfinite(s.values[i - 1])) {
        cv::line(image, to_px(i - 1, s.values[i - 1]), to_px(i, s.values[i]), s.colour, 1, cv::LINE_AA);
      }
    }
}

}  // namespace

cv::Mat PlotPoseAxes(const std::string& title, const std::vector<std::vector<Series>>& panels,
                     const std::vector<std::string>& panel_names, int width) {
  const int height = kTop + static_cast<int>(panels.size()) * (kPanelHeight + kGap);
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(image, title, {kLeft, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0));
  int legend_x = width - kRight;
  if (!panels.empty())
    for (auto it = panels.front().rbegin(); it != panels.front().rend(); ++it) {
      legend_x -= 12 + 9 * static_cast<int>(it->label.size()) + 24;
      cv::line(image, {legend_x, 15}, {legend_x + 18, 15}, it->colour, 2);
      cv::putText(image, it->label, {legend_x + 22, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0));
    }
  for (size_t p = 0; p < panels.size(); ++p) {
    const cv::Rect area(kLeft, kTop + static_cast<int>(p) * (kPanelHeight + kGap), width - kLeft - kRight, kPanelHeight);
    DrawPanel(image, area, p < panel_names.size() ? panel_names[p] : "", panels[p]);
  }
  cv::putText(image, "frame", {width / 2, height - 8}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(60, 60, 60));
  return image;
}

}  // namespace gazed::flattrack_eval
