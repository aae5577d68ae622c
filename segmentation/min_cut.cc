#include "segmentation/min_cut.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc/detail/gcgraph.hpp>

#include "common/option_checks.h"

namespace gazed::segmentation {
namespace {

// Half of the 16-neighbourhood of figure 3-6 (the other half is the same edges reversed).
constexpr int kOffsets[8][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}, {2, 1}, {1, 2}, {-1, 2}, {-2, 1}};

void CheckEvidence(const cv::Mat& m, const char* name, const cv::Mat& other) {
  if (m.empty() || m.type() != CV_32FC1) {
    throw std::invalid_argument(std::string("MinCutFigureGround: ") + name + " must be a non-empty CV_32FC1 image");
  }
  if (m.size() != other.size()) throw std::invalid_argument("MinCutFigureGround: foreground and background differ in size");
  double lo = 0;
  cv::minMaxLoc(m, &lo);
  if (!(lo >= 0) || !cv::checkRange(m)) {
    throw std::invalid_argument(std::string("MinCutFigureGround: ") + name + " has a negative or non-finite cost");
  }
}

}  // namespace

bool MinCutOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.AtLeast("assigned_factor", assigned_factor, 1.0);
  return check.Done(error);
}

cv::Mat MinCutFigureGround(const cv::Mat& foreground, const cv::Mat& background, const MinCutOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("min cut options: " + error);
  CheckEvidence(foreground, "foreground", background);
  CheckEvidence(background, "background", foreground);
  const int rows = foreground.rows, cols = foreground.cols;
  cv::detail::GCGraph<float> graph(static_cast<unsigned>(rows * cols), static_cast<unsigned>(rows * cols * 8));
  for (int y = 0; y < rows; ++y) {
    const float* fg = foreground.ptr<float>(y);
    const float* bg = background.ptr<float>(y);
    for (int x = 0; x < cols; ++x) {
      graph.addVtx();
      const bool border = x == 0 || y == 0 || x == cols - 1 || y == rows - 1;
      graph.addTermWeights(y * cols + x, fg[x], options.border_is_background && border ? kCertain : bg[x]);
    }
  }
  const cv::Mat evidence = (foreground > 0) | (background > 0);
  const auto assigned = [&](int x, int y) { return evidence.at<uchar>(y, x) != 0; };
  for (int y = 0; y < rows; ++y) {
    for (int x = 0; x < cols; ++x) {
      for (const auto& [dx, dy] : kOffsets) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || nx >= cols || ny >= rows) continue;
        const double d = std::hypot(dx, dy);
        const float w = static_cast<float>(assigned(x, y) && assigned(nx, ny) ? options.assigned_factor * d : d);
        graph.addEdges(y * cols + x, ny * cols + nx, w, w);
      }
    }
  }
  graph.maxFlow();
  cv::Mat figure(rows, cols, CV_8UC1);
  for (int y = 0; y < rows; ++y) {
    uchar* out = figure.ptr<uchar>(y);
    for (int x = 0; x < cols; ++x) out[x] = graph.inSourceSegment(y * cols + x) ? 255 : 0;
  }
  return figure;
}

}  // namespace gazed::segmentation
