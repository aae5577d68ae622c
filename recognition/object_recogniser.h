#pragma once

#include <map>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "recognition/orientation_filter.h"
#include "recognition/oriented_regions.h"
#include "recognition/pair_hash.h"

namespace gazed::recognition {

/// Objects learned from their segmented views and found again (thesis 5.3, 5.8): pair
/// hashing proposes where each known object is and which regions make it up; independent
/// checks then confirm each proposal: the colours inside its mask against the object's
/// views (Swain and Ballard's intersection, the best view's), the share of the edges on
/// it its votes came from, and the directions of those edges against the object's views'
/// (a ball's go every way, a cube's three). Proposals are ranked by votes times the three,
/// and one lying mostly on a stronger one's segmentation is explained away by it.
/// Pair hashing alone is fooled by objects with many edges like the scene's, or a simple
/// shape of the same colour; the checks are cheap because they look only inside the
/// proposals. Not thread-safe.
class ObjectRecogniser {
 public:
  /// `filter` must outlive the recogniser.
  explicit ObjectRecogniser(const OrientationFilter& filter, const PairHashOptions& hashing = {},
                            const OrientedRegionOptions& regions = {});

  /// Learns a view of `object` (id >= 0): `rgb` CV_8UC3 with its segmentation `mask`.
  /// Returns the pairs entered. @throws std::invalid_argument as PairHash::AddView, or
  /// for an empty mask.
  int AddView(int object, const cv::Mat& rgb, const cv::Mat& mask);
  void Forget(int object);

  /// The known objects in `rgb`, best first; Detection::votes is then the confirmed
  /// score, the votes times the colour similarity in [0, 1].
  std::vector<Detection> Recognise(const cv::Mat& rgb) const;
  /// As Recognise, on regions already grown on `rgb`.
  std::vector<Detection> Recognise(const OrientedRegions& regions, const cv::Mat& rgb) const;

  /// How alike `colour` (ColourHistogram) is to the most alike of `object`'s views,
  /// histogram intersection in [0, 1]; 0 for an unknown object.
  double ColourSimilarity(int object, const cv::Mat& colour) const;

  /// Objects with views.
  size_t objects() const { return colours_.size(); }
  /// `object`'s views; 0 for an unknown one.
  int views(int object) const {
    const auto found = colours_.find(object);
    return found == colours_.end() ? 0 : static_cast<int>(found->second.size());
  }
  const PairHash& hash() const { return hash_; }

 private:
  static constexpr int kEdgeBins = 18;
  /// The directions of the regions on `mask`, area-weighted, in kEdgeBins of [0, pi), summing to 1.
  static std::vector<float> EdgeDirections(const OrientedRegions& regions, const cv::Mat& mask);
  /// Histogram intersection of `directions` with the most alike of `object`'s views', at the best turn.
  double EdgeSimilarity(int object, const std::vector<float>& directions) const;

  const OrientationFilter& filter_;
  OrientedRegionOptions regions_;
  PairHash hash_;
  std::map<int, std::vector<cv::Mat>> colours_;  // per object, each view's colour histogram
  std::map<int, std::vector<std::vector<float>>> directions_;  // per object, each view's EdgeDirections
};

}  // namespace gazed::recognition
