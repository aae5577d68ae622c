#include "clients/flattrack_eval/pose_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace gazed::flattrack_eval {
namespace {

// Rows from the top: the title, the legend, then each panel under its own axis label; the
// frame ticks' labels and "frame" under the last panel.
constexpr int kTitleY = 22, kLegendY = 46, kLabelRow = 20, kPanelHeight = 200, kGap = 8, kBottom = 44;
constexpr int kLeft = 60, kRight = 20;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
const cv::Scalar kInk(0, 0, 0), kGrey(60, 60, 60), kGrid(225, 225, 225), kFrame(160, 160, 160);

// A round step (1, 2 or 5 times a power of ten) giving at most `count` intervals over `range`.
double NiceStep(double range, int count) {
  const double raw = std::max(range, 1e-9) / count;
  const double power = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * power >= raw) return m * power;
  return 10 * power;
}

std::string TickText(double value, double step) {
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, std::abs(value) < step * 1e-6 ? 0.0 : value);
  return text;
}

// Maps frame index and value into a panel's area.
struct Axes {
  cv::Rect area;
  size_t frames;
  double lo, hi;
  cv::Point At(size_t i, double v) const {
    return {area.x + static_cast<int>(std::lround(static_cast<double>(i) * (area.width - 1) / static_cast<double>(frames - 1))),
            area.y + static_cast<int>(std::lround((hi - v) / (hi - lo) * (area.height - 1)))};
  }
};

Axes PanelAxes(const Panel& panel, cv::Rect area, size_t frames) {
  double lo = panel.lo, hi = panel.hi;
  if (panel.fit) {
    for (const Series& s : panel.series)
      for (double v : s.values)
        if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    const double pad = 0.08 * (hi - lo);
    lo -= pad, hi += pad;
  }
  return {area, frames, lo, hi};
}

void DrawPanel(cv::Mat& image, const Axes& axes, const Panel& panel, bool frame_labels) {
  const cv::Rect& area = axes.area;
  const double y_step = NiceStep(axes.hi - axes.lo, 5);
  for (double tick = std::ceil(axes.lo / y_step) * y_step; tick <= axes.hi; tick += y_step) {
    const int y = axes.At(0, tick).y;
    cv::line(image, {area.x, y}, {area.x + area.width - 1, y}, kGrid);
    cv::putText(image, TickText(tick, y_step), {4, y + 4}, kFont, 0.4, kGrey);
  }
  const double x_step = NiceStep(static_cast<double>(axes.frames - 1), 10);
  for (double frame = 0; frame <= static_cast<double>(axes.frames - 1); frame += x_step) {
    const int x = axes.At(static_cast<size_t>(frame), 0).x, bottom = area.y + area.height - 1;
    cv::line(image, {x, bottom}, {x, bottom - 5}, kFrame);
    if (!frame_labels) continue;
    const std::string text = TickText(frame, x_step);
    const int half = cv::getTextSize(text, kFont, 0.4, 1, nullptr).width / 2;
    cv::putText(image, text, {x - half, bottom + 16}, kFont, 0.4, kGrey);
  }
  cv::rectangle(image, area, kFrame);
  cv::putText(image, panel.axis_label, {area.x, area.y - 6}, kFont, 0.5, kInk);
  for (const Series& s : panel.series)
    for (size_t i = 0; i < s.values.size(); ++i) {
      if (!std::isfinite(s.values[i])) continue;
      if (s.dots) {
        cv::circle(image, axes.At(i, s.values[i]), 2, s.colour, cv::FILLED);
      } else if (i > 0 && std::isfinite(s.values[i - 1])) {
        cv::line(image, axes.At(i - 1, s.values[i - 1]), axes.At(i, s.values[i]), s.colour, 1, cv::LINE_AA);
      }
    }
}

// A line or a dot, then the label, left to right.
void DrawLegend(cv::Mat& image, const std::vector<Series>& series) {
  int x = kLeft;
  for (const Series& s : series) {
    if (s.dots) cv::circle(image, {x + 9, kLegendY - 4}, 3, s.colour, cv::FILLED);
    else cv::line(image, {x, kLegendY - 4}, {x + 18, kLegendY - 4}, s.colour, 2);
    cv::putText(image, s.label, {x + 24, kLegendY}, kFont, 0.45, kInk);
    x += 24 + cv::getTextSize(s.label, kFont, 0.45, 1, nullptr).width + 20;
  }
}

}  // namespace

cv::Mat PlotPanels(const std::string& title, const std::vector<Panel>& panels, int width) {
  const int panel_count = static_cast<int>(panels.size());
  const int height = kLegendY + panel_count * (kGap + kLabelRow + kPanelHeight) + kBottom;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int plot_width = width - kLeft - kRight, title_width = cv::getTextSize(title, kFont, 0.55, 1, nullptr).width;
  cv::putText(image, title, {kLeft, kTitleY}, kFont, 0.55 * std::min(1.0, plot_width / std::max(1.0, 1.0 * title_width)),
              kInk);
  if (!panels.empty()) DrawLegend(image, panels.front().series);
  size_t frames = 2;
  for (const Panel& panel : panels)
    for (const Series& s : panel.series) frames = std::max(frames, s.values.size());
  for (int p = 0; p < panel_count; ++p) {
    const int top = kLegendY + p * (kGap + kLabelRow + kPanelHeight) + kGap + kLabelRow;
    const Panel& panel = panels[static_cast<size_t>(p)];
    DrawPanel(image, PanelAxes(panel, cv::Rect(kLeft, top, plot_width, kPanelHeight), frames), panel, p + 1 == panel_count);
  }
  const int label_width = cv::getTextSize("frame", kFont, 0.45, 1, nullptr).width;
  cv::putText(image, "frame", {kLeft + plot_width / 2 - label_width / 2, height - 8}, kFont, 0.45, kGrey);
  return image;
}

}  // namespace gazed::flattrack_eval
