#include "headpose/tracker_mesh.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "common/option_checks.h"
#include "headpose/head_outline.h"

namespace gazed::headpose {

bool TrackerMeshOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Positive("spacing_px", spacing_px);
  check.AtLeast("patch_px", patch_px, 3);
  check.AtLeast("min_texture", min_texture, 0);
  check.Positive("max_match_error", max_match_error);
  check.AtLeast("residual_px", residual_px, 0);
  check.AtLeast("residual_fraction", residual_fraction, 0);
  check.Positive("max_strikes", max_strikes);
  check.Require(outline_margin > 0 && outline_margin <= 1, "outline_margin", outline_margin, "in (0, 1]");
  return check.Done(error);
}

TrackerMesh::TrackerMesh(const TrackerMeshOptions& options) : options_(options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("tracker mesh options: " + error);
}

void TrackerMesh::Populate(const cv::Mat& gray, const cv::RotatedRect& outline) {
  const int half = options_.patch_px / 2 + 1;
  const cv::Rect roi = outline.boundingRect() & cv::Rect(half, half, gray.cols - 2 * half, gray.rows - 2 * half);
  if (roi.width < options_.spacing_px || roi.height < options_.spacing_px) return;
  cv::Mat texture;
  cv::cornerMinEigenVal(gray(roi), texture, options_.patch_px, 3);
  // Occupancy of the grid cells, so each cell holds at most one node.
  const int s = options_.spacing_px;
  cv::Mat1b taken = cv::Mat1b::zeros(roi.height / s + 1, roi.width / s + 1);
  for (const auto& n : nodes_) {
    const int cx = static_cast<int>((n.p.x - roi.x) / s), cy = static_cast<int>((n.p.y - roi.y) / s);
    if (cx >= 0 && cy >= 0 && cx < taken.cols && cy < taken.rows) taken(cy, cx) = 1;
  }
  const float min_eig = static_cast<float>(options_.min_texture);
  for (int cy = 0; cy < taken.rows; ++cy)
    for (int cx = 0; cx < taken.cols; ++cx) {
      if (taken(cy, cx)) continue;
      const int x = cx * s + s / 2, y = cy * s + s / 2;
      if (x >= roi.width || y >= roi.height || texture.at<float>(y, x) < min_eig) continue;
      const cv::Point2f p(static_cast<float>(roi.x + x), static_cast<float>(roi.y + y));
      if (EllipseRadius(outline, p) > options_.outline_margin) continue;
      MeshNode n;
      n.p = n.prev = p;
      nodes_.push_back(n);
    }
}

std::optional<Similarity> TrackerMesh::Track(const cv::Mat& prev, const cv::Mat& cur) {
  std::vector<cv::Point2f> from, to;
  for (const auto& n : nodes_) from.push_back(n.p);
  if (from.size() < 3) {
    nodes_.clear();
    return std::nullopt;
  }
  std::vector<unsigned char> status;
  std::vector<float> error;
  cv::calcOpticalFlowPyrLK(prev, cur, from, to, status, error, cv::Size(options_.patch_px, options_.patch_px), 2,
                           cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 10, 0.03));
  std::vector<cv::Point2f> good_from, good_to;
  for (size_t i = 0; i < from.size(); ++i)
    if (status[i] && error[i] <= options_.max_match_error) good_from.push_back(from[i]), good_to.push_back(to[i]);
  const std::optional<Similarity> motion = FitSimilarity(good_from, good_to, 1.5);
  std::vector<MeshNode> kept;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    if (!status[i] || error[i] > options_.max_match_error || !motion) continue;
    MeshNode n = nodes_[i];
    n.prev = from[i];
    n.p = to[i];
    const cv::Point2d predicted = motion->Apply(from[i]);
    const double residual = std::hypot(to[i].x - predicted.x, to[i].y - predicted.y);
    const double own = std::hypot(predicted.x - from[i].x, predicted.y - from[i].y);
    n.strikes = residual > options_.residual_px + options_.residual_fraction * own ? n.strikes + 1 : 0;
    ++n.age;
    if (n.strikes < options_.max_strikes) kept.push_back(n);
  }
  nodes_ = std::move(kept);
  return motion;
}

void TrackerMesh::Prune(const cv::RotatedRect& outline) {
  std::erase_if(nodes_, [&](const MeshNode& n) { return EllipseRadius(outline, n.p) > options_.outline_margin; });
}

}  // namespace gazed::headpose
