#include "headpose/eye_paths.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"
#include "common/units.h"

namespace gazed::headpose {
namespace {

constexpr float kBlocked = 1e6f;

struct Lattice {
  int cols, rows;
  cv::Mat1f cost;  // rows x cols
};

Lattice MakeLattice(const cv::Mat& cost, const cv::Mat& face_mask, const cv::Rect& band, int step) {
  Lattice l{band.width / step, band.height / step, {}};
  l.cost.create(l.rows, l.cols);
  for (int j = 0; j < l.rows; ++j)
    for (int k = 0; k < l.cols; ++k) {
      const cv::Point p(band.x + k * step + step / 2, band.y + j * step + step / 2);
      l.cost(j, k) = face_mask.at<unsigned char>(p) ? cost.at<unsigned char>(p) : kBlocked;
    }
  return l;
}

// Viterbi from (row j0, first column): one pass gives the best path to every row of the
// last column; each column is a time step and each row a state with three transitions.
void ViterbiFrom(const Lattice& l, int j0, cv::Mat1f& acc, cv::Mat1b& back) {
  acc.create(l.rows, l.cols);
  back.create(l.rows, l.cols);
  acc.setTo(std::numeric_limits<float>::infinity());
  acc(j0, 0) = l.cost(j0, 0);
  for (int k = 1; k < l.cols; ++k)
    for (int j = 0; j < l.rows; ++j) {
      float best = std::numeric_limits<float>::infinity();
      unsigned char arg = 1;
      for (int d = -1; d <= 1; ++d) {
        const int jp = j + d;
        if (jp < 0 || jp >= l.rows) continue;
        if (acc(jp, k - 1) < best) best = acc(jp, k - 1), arg = static_cast<unsigned char>(d + 1);
      }
      acc(j, k) = best + l.cost(j, k);
      back(j, k) = arg;
    }
}

struct Region {
  double weight = 0, max_cost = 0, wx = 0, wy = 0;
  int cells = 0;
};

}  // namespace

cv::Mat EyePathCost(const cv::Mat& gray, const cv::Mat& skin_likelihood, double darkness_weight) {
  cv::Mat dark = 255 - gray;
  if (skin_likelihood.empty()) return dark;
  cv::Mat cost;
  cv::addWeighted(dark, darkness_weight, 255 - skin_likelihood, 1 - darkness_weight, 0, cost);
  return cost;
}

bool EyePathsOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Positive("grid_step", grid_step);
  check.AtLeast("max_end_rise", max_end_rise, 0);
  check.InRange("min_separation", min_separation, 0.0, 1.0);
  check.Require(max_separation >= min_separation && max_separation <= 1, "max_separation", max_separation,
                "in [min_separation " + OptionChecks::Text(min_separation) + ", 1]");
  check.Require(max_tilt_deg >= 0 && max_tilt_deg < 90, "max_tilt_deg", max_tilt_deg, "in [0, 90)");
  check.Positive("min_region_cells", min_region_cells);
  check.AtLeast("max_region_cells", max_region_cells, min_region_cells);
  check.AtLeast("min_contrast", min_contrast, 0);
  return check.Done(error);
}

EyePathsResult FindEyes(const cv::Mat& cost, const cv::Mat& face_mask, const cv::Rect& band,
                        const EyePathsOptions& options) {
  EyePathsResult result;
  const int step = options.grid_step;
  const cv::Rect clipped = band & cv::Rect(0, 0, cost.cols, cost.rows);
  cv::Mat smooth;  // highlights and single dark pixels are not eyes
  cv::GaussianBlur(cost, smooth, cv::Size(0, 0), 1.0);
  const Lattice l = MakeLattice(smooth, face_mask, clipped, step);
  if (l.cols < 4 || l.rows < 3) return result;
  cv::Mat1i visits = cv::Mat1i::zeros(l.rows, l.cols);
  cv::Mat1f acc;
  cv::Mat1b back;
  double path_cost_sum = 0;
  int path_cells = 0;
  for (int j0 = 0; j0 < l.rows; ++j0) {
    if (l.cost(j0, 0) >= kBlocked) continue;
    ViterbiFrom(l, j0, acc, back);
    for (int j1 = std::max(0, j0 - options.max_end_rise); j1 <= std::min(l.rows - 1, j0 + options.max_end_rise); ++j1) {
      if (acc(j1, l.cols - 1) >= kBlocked) continue;
      std::vector<cv::Point> path(l.cols);
      int j = j1;
      for (int k = l.cols - 1; k >= 0; --k) {
        path[k] = cv::Point(clipped.x + k * step + step / 2, clipped.y + j * step + step / 2);
        ++visits(j, k);
        path_cost_sum += l.cost(j, k);
        ++path_cells;
        if (k > 0) j += back(j, k) - 1;
      }
      result.paths.push_back(std::move(path));
    }
  }
  if (path_cells == 0) return result;
  const double path_mean = path_cost_sum / path_cells;
  // Avoided cells: unvisited, inside the face, with a path above and below in the column.
  cv::Mat1b avoided = cv::Mat1b::zeros(l.rows, l.cols);
  for (int k = 0; k < l.cols; ++k) {
    int first = -1, last = -1;
    for (int j = 0; j < l.rows; ++j)
      if (visits(j, k) > 0) last = j, first = first < 0 ? j : first;
    for (int j = first + 1; j < last; ++j)
      if (visits(j, k) == 0 && l.cost(j, k) < kBlocked) avoided(j, k) = 255;
  }
  cv::Mat labels;
  const int n = cv::connectedComponents(avoided, labels, 4, CV_32S);
  std::vector<Region> regions(static_cast<size_t>(n));
  for (int j = 0; j < l.rows; ++j)
    for (int k = 0; k < l.cols; ++k) {
      const int id = labels.at<int>(j, k);
      if (id == 0) continue;
      Region& r = regions[static_cast<size_t>(id)];
      // The centre is weighted by how much costlier than the paths a cell is.
      const double c = l.cost(j, k), w = std::max(0.0, c - path_mean) + 1e-3;
      r.weight += w;
      r.max_cost = std::max(r.max_cost, c);
      r.wx += w * (clipped.x + k * step + step / 2.0);
      r.wy += w * (clipped.y + j * step + step / 2.0);
      ++r.cells;
    }
  const double width = clipped.width;
  const double max_slope = std::tan(Rad(options.max_tilt_deg));
  double best = -1;
  for (int a = 1; a < n; ++a)
    for (int b = 1; b < n; ++b) {
      const Region& ra = regions[static_cast<size_t>(a)];
      const Region& rb = regions[static_cast<size_t>(b)];
      if (a == b || ra.cells < options.min_region_cells || rb.cells < options.min_region_cells ||
          ra.cells > options.max_region_cells || rb.cells > options.max_region_cells)
        continue;
      const cv::Point2f pa(static_cast<float>(ra.wx / ra.weight), static_cast<float>(ra.wy / ra.weight));
      const cv::Point2f pb(static_cast<float>(rb.wx / rb.weight), static_cast<float>(rb.wy / rb.weight));
      const double dx = pb.x - pa.x, dy = pb.y - pa.y;
      if (dx < options.min_separation * width || dx > options.max_separation * width || std::abs(dy) > max_slope * dx)
        continue;
      const double contrast = std::min(ra.max_cost, rb.max_cost) - path_mean;
      if (contrast < options.min_contrast || contrast <= best) continue;
      best = contrast;
      result.eyes = {true, pa, pb, contrast};
    }
  return result;
}

}  // namespace gazed::headpose
