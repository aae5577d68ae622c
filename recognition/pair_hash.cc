#include "recognition/pair_hash.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"

namespace gazed::recognition {
namespace {

// A region is implicated in a detection if it took part in at least this share of the
// agreeing votes that its most implicated region did.
constexpr double kImplicatedShare = 0.2;

struct Vote {
  cv::Point2f at;
  float log_scale;
  int first, second;  // the regions
};

// The unit vector from a to b and the one a quarter turn from it (image axes).
std::pair<cv::Point2f, cv::Point2f> Frame(cv::Point2f a, cv::Point2f b) {
  const cv::Point2f d = b - a;
  const float length = std::hypot(d.x, d.y);
  const cv::Point2f along = d / length;
  return {along, cv::Point2f(-along.y, along.x)};
}

struct Peak {
  std::vector<const Vote*> agreed;  // near the peak and at its scale
  std::vector<const Vote*> rest;    // away from the peak
};

// The strongest place and scale that the votes agree on: the votes that agree, and those
// away from it, which may agree on another place.
Peak Consensus(const std::vector<const Vote*>& votes, cv::Size image, const PairHashOptions& options) {
  const int cell = options.cell_px;
  cv::Mat grid = cv::Mat::zeros((image.height + cell - 1) / cell, (image.width + cell - 1) / cell, CV_32FC1);
  for (const Vote* v : votes) grid.at<float>(static_cast<int>(v->at.y) / cell, static_cast<int>(v->at.x) / cell) += 1;
  const int side = 2 * options.peak_radius_cells + 1;
  cv::boxFilter(grid, grid, -1, {side, side}, {-1, -1}, false, cv::BORDER_CONSTANT);
  cv::Point peak;
  cv::minMaxLoc(grid, nullptr, nullptr, nullptr, &peak);
  const float reach = static_cast<float>((options.peak_radius_cells + 0.5) * cell);
  const cv::Point2f centre((peak.x + 0.5f) * cell, (peak.y + 0.5f) * cell);
  Peak peak_votes;
  std::vector<const Vote*> near;
  for (const Vote* v : votes) {
    const bool at_peak = std::abs(v->at.x - centre.x) <= reach && std::abs(v->at.y - centre.y) <= reach;
    (at_peak ? near : peak_votes.rest).push_back(v);
  }
  // The consensus scale: the densest window of scales among them (thesis 5.3).
  std::vector<float> scales;
  for (const Vote* v : near) scales.push_back(v->log_scale);
  std::sort(scales.begin(), scales.end());
  float best = 0;
  size_t most = 0;
  for (size_t i = 0, j = 0; i < scales.size(); ++i) {
    while (scales[i] - scales[j] > 2 * options.scale_tolerance) ++j;
    if (i - j + 1 > most) most = i - j + 1, best = 0.5f * (scales[i] + scales[j]);
  }
  for (const Vote* v : near) {
    if (std::abs(v->log_scale - best) <= options.scale_tolerance) peak_votes.agreed.push_back(v);
  }
  return peak_votes;
}

// The convex hull of the regions' pixels, filled (thesis 5.6: the regions that located the
// object, grouped and filled in).
cv::Mat Filled(const cv::Mat& labels, const std::vector<int>& regions) {
  std::vector<bool> wanted;  // by label: region i is label i + 1
  for (const int i : regions) {
    if (static_cast<size_t>(i) + 1 >= wanted.size()) wanted.resize(static_cast<size_t>(i) + 2, false);
    wanted[static_cast<size_t>(i) + 1] = true;
  }
  std::vector<cv::Point> pixels, hull;
  for (int y = 0; y < labels.rows; ++y) {  // one pass, not one per region: every proposal is filled
    const int* label = labels.ptr<int>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (label[x] > 0 && static_cast<size_t>(label[x]) < wanted.size() && wanted[static_cast<size_t>(label[x])]) pixels.emplace_back(x, y);
    }
  }
  cv::Mat mask = cv::Mat::zeros(labels.size(), CV_8UC1);
  if (pixels.empty()) return mask;
  cv::convexHull(pixels, hull);
  cv::fillConvexPoly(mask, hull, cv::Scalar(255));
  return mask;
}

// One peak's votes as a detection: where they put the object, at what scale, and the regions
// behind them.
Detection Proposal(int object, const std::vector<const Vote*>& agreed, const cv::Mat& labels) {
  Detection d;
  d.object = object;
  d.votes = static_cast<double>(agreed.size());
  cv::Point2f sum(0, 0);
  double log_scale = 0;
  std::map<int, int> implicated;  // region -> agreeing votes it took part in
  for (const Vote* v : agreed) {
    sum += v->at;
    log_scale += v->log_scale;
    ++implicated[v->first];
    ++implicated[v->second];
  }
  d.centre = sum / static_cast<float>(agreed.size());
  d.scale = std::exp2(log_scale / static_cast<double>(agreed.size()));
  // A region that agreed by chance takes part in one or two votes; the object's in many.
  int most = 0;
  for (const auto& [region, count] : implicated) most = std::max(most, count);
  for (const auto& [region, count] : implicated) {
    if (count >= std::max(2.0, kImplicatedShare * most)) d.implicated.push_back(region);
  }
  d.mask = Filled(labels, d.implicated);
  return d;
}

}  // namespace

bool PairHashOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("max_pair_fraction", max_pair_fraction, 1e-6, 1.0);
  check.InRange("cell_px", cell_px, 1, 32);
  check.InRange("peak_radius_cells", peak_radius_cells, 0, 8);
  check.InRange("scale_tolerance", scale_tolerance, 1e-6, 2.0);
  check.InRange("min_votes", min_votes, 1e-9, 1e9);
  check.InRange("proposals_per_object", proposals_per_object, 1, 16);
  return check.Done(error);
}

PairHash::PairHash(const PairHashOptions& options) : options_(options) {
  if (std::string why; !options.IsValid(&why)) throw std::invalid_argument("PairHashOptions: " + why);
}

int PairHash::AddView(int object, const OrientedRegions& regions, const cv::Mat& rgb, const cv::Mat& mask) {
  if (object < 0) throw std::invalid_argument("PairHash::AddView: object ids are >= 0, not " + std::to_string(object));
  if (rgb.type() != CV_8UC3 || mask.type() != CV_8UC1 || rgb.size() != mask.size() || regions.labels.size() != rgb.size()) {
    throw std::invalid_argument("PairHash::AddView: the view must be CV_8UC3 with a CV_8UC1 mask and regions of its size");
  }
  const cv::Moments m = cv::moments(mask, true);
  if (m.m00 <= 0) return 0;
  const cv::Point2f centre(static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00));
  cv::Mat near;  // a region on the boundary has its centre on either side of the cut's edge
  cv::dilate(mask, near, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
  std::vector<const OrientedRegion*> on;
  for (const OrientedRegion& r : regions.regions) {
    if (near.at<uint8_t>(cv::Point(r.centre)) != 0) on.push_back(&r);
  }
  int entered = 0;
  for (const OrientedRegion* a : on) {
    for (const OrientedRegion* b : on) {
      if (a == b) continue;
      const std::array<cv::Point, 3> quarters = QuarterPoints(*a, *b);
      if (std::any_of(quarters.begin(), quarters.end(), [&](cv::Point p) { return mask.at<uint8_t>(p) == 0; })) continue;
      const PairKeys keys = KeysOf(*a, *b, rgb, true);
      if (keys.empty()) continue;
      const auto [along, across] = Frame(a->centre, b->centre);
      const cv::Point2f to_centre = centre - a->centre;
      const float distance = static_cast<float>(cv::norm(b->centre - a->centre));
      for (const PairKey key : keys) {
        table_[key].push_back({object, to_centre.dot(along) / distance, to_centre.dot(across) / distance, distance});
      }
      ++entered;
      entries_ += static_cast<size_t>(keys.count);
    }
  }
  return entered;
}

void PairHash::Forget(int object) {
  for (auto it = table_.begin(); it != table_.end();) {
    std::vector<Entry>& entries = it->second;
    const size_t before = entries.size();
    std::erase_if(entries, [&](const Entry& e) { return e.object == object; });
    entries_ -= before - entries.size();
    it = entries.empty() ? table_.erase(it) : std::next(it);
  }
}

std::vector<Detection> PairHash::Match(const OrientedRegions& regions, const cv::Mat& rgb) const {
  if (rgb.type() != CV_8UC3 || regions.labels.size() != rgb.size()) {
    throw std::invalid_argument("PairHash::Match: the image must be CV_8UC3 with regions of its size");
  }
  const cv::Rect image(0, 0, rgb.cols, rgb.rows);
  const double max_distance = options_.max_pair_fraction * std::max(rgb.cols, rgb.rows);
  std::map<int, std::vector<Vote>> votes;  // by object
  const std::vector<OrientedRegion>& r = regions.regions;
  for (size_t i = 0; i < r.size(); ++i) {
    for (size_t j = 0; j < r.size(); ++j) {
      if (i == j) continue;
      const float distance = static_cast<float>(cv::norm(r[j].centre - r[i].centre));
      if (distance > max_distance) continue;
      const PairKeys key = KeysOf(r[i], r[j], rgb);
      if (key.empty()) continue;
      const auto hit = table_.find(key.key[0]);
      if (hit == table_.end()) continue;
      const auto [along, across] = Frame(r[i].centre, r[j].centre);
      for (const Entry& e : hit->second) {
        const cv::Point2f at = r[i].centre + distance * (e.along * along + e.across * across);
        if (!image.contains(cv::Point(at))) continue;
        votes[e.object].push_back({at, std::log2(distance / e.distance), static_cast<int>(i), static_cast<int>(j)});
      }
    }
  }
  std::vector<Detection> detections;
  for (const auto& [object, cast] : votes) {
    std::vector<const Vote*> left;
    for (const Vote& v : cast) left.push_back(&v);
    for (int k = 0; k < options_.proposals_per_object; ++k) {
      Peak peak = Consensus(left, rgb.size(), options_);
      if (static_cast<double>(peak.agreed.size()) < options_.min_votes) break;
      detections.push_back(Proposal(object, peak.agreed, regions.labels));
      left = std::move(peak.rest);
    }
  }
  std::sort(detections.begin(), detections.end(), [](const Detection& a, const Detection& b) { return a.votes > b.votes; });
  return detections;
}

}  // namespace gazed::recognition
