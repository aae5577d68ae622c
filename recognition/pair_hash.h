#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "recognition/oriented_regions.h"
#include "recognition/pair_features.h"

namespace gazed::recognition {

struct PairHashOptions {
  /// Pairs farther apart than this share of the image's larger side are not matched, (0, 1]:
  /// they rarely lie on one object and their number grows with the square.
  double max_pair_fraction = 0.5;
  int cell_px = 4;  ///< the centre votes' grid, px, [1, 32]
  /// Votes within this many cells of a peak count for it, [0, 8].
  int peak_radius_cells = 2;
  /// Votes whose scale is within this of the peak's consensus scale count, log2 units, (0, 2].
  double scale_tolerance = 0.3;
  double min_votes = 6;  ///< a detection needs at least this many coherent votes, > 0
  /// Peaks of each object's votes proposed, strongest first, [1, 16]. The strongest can be a
  /// chance agreement (on the arm, at twice the object's scale) that the recogniser's checks
  /// refuse, with the object itself a close second. Three took the four objects'
  /// half-occluded dev error from 13.3% to 0%, and the naming session's finds of the bottle
  /// from one in seven to all (with the steered catalog, which gives more regions and so
  /// more chance agreements); held out on eleven objects they raise the best other object's
  /// confirmed score (p90 26.6 -> 31.4, past the service's sighting threshold).
  int proposals_per_object = 3;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// Where a known object was found in an image.
struct Detection {
  int object = 0;
  cv::Point2f centre;    ///< image pixels: where its views' mask centroids would be
  double scale = 1;      ///< its size against its training views'
  double votes = 0;      ///< coherent votes for it: its confidence
  std::vector<int> implicated;  ///< indices of the regions whose pairs voted for it
  cv::Mat mask;          ///< CV_8UC1: the implicated regions filled in (thesis 5.6)
};

/// Geometric hashing with rich features (thesis 5.2, 5.3): every pair of oriented regions
/// in a training view of an object is entered by its PairKey, with where the object's
/// centre lies from it. Matching looks up every pair of an image's regions, each hit
/// votes for a centre, and the votes that agree in place and in scale are a detection;
/// the regions behind them segment the object. Online: views can be added between
/// matches (5.8). Not thread-safe.
class PairHash {
 public:
  /// @throws std::invalid_argument for bad options.
  explicit PairHash(const PairHashOptions& options = {});

  /// Enters a view of `object` (any id >= 0): the pairs of `regions` (grown on `rgb`) whose
  /// centres lie on `mask` (CV_8UC1, the view's poked segmentation) and whose quarter points
  /// do. Returns the pairs entered.
  /// @throws std::invalid_argument for images of other sizes or types, or a negative id.
  int AddView(int object, const OrientedRegions& regions, const cv::Mat& rgb, const cv::Mat& mask);
  void Forget(int object);

  /// The proposals (up to proposals_per_object, each a peak of the object's votes) of each
  /// known object in an image with `regions` grown on `rgb`, strongest first, those with at
  /// least min_votes.
  std::vector<Detection> Match(const OrientedRegions& regions, const cv::Mat& rgb) const;

  size_t entries() const { return entries_; }
  /// Memory the table holds, bytes: its entries, keys and the hash map's own nodes.
  size_t bytes() const {
    return entries_ * sizeof(Entry) + table_.size() * (sizeof(PairKey) + sizeof(std::vector<Entry>) + 2 * sizeof(void*)) +
           table_.bucket_count() * sizeof(void*);
  }

 private:
  struct Entry {
    int object;
    float along, across;  // the centre from the first region, in units of the pair's vector
    float distance;       // the pair's length in its view, px
  };
  PairHashOptions options_;
  std::unordered_map<PairKey, std::vector<Entry>> table_;
  size_t entries_ = 0;
};

}  // namespace gazed::recognition
