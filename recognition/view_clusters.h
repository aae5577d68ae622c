#pragma once

#include <string>
#include <vector>

#include "recognition/view_signature.h"

namespace gazed::recognition {

struct ViewClusterOptions {
  int neighbours = 2;  ///< each view is linked to this many views most like it, [1, 10]
  /// ... that are at least this alike (ColourSimilarity): a view like no other stays alone.
  /// [0, 1]
  double min_similarity = 0.6;

  bool IsValid(std::string* error) const;
};

/// Views grouped offline with no labels (thesis 5.10, 5.11), all at once, so the order
/// they came in does not matter as it does to online enrolment (which joins a view to the
/// first object it is taken for): each view is linked to its nearest by colour
/// (ColourSimilarity: the nearest view by colour is of the same object 99% of the time,
/// thesis 5.10), and a group is what the links connect. A group label per view, 0 to k-1 in order of first view.
/// @throws std::invalid_argument for bad options.
/// `colours`: each view's ColourHistogram.
std::vector<int> ClusterViews(const std::vector<cv::Mat>& colours, const ViewClusterOptions& options = {});

/// The stabilised interface (5.11): labels of a new clustering turned into ids that keep
/// their meaning. Each group takes the id most of its views had (`previous`, -1 for a view
/// that had none), one group an id, largest overlaps first; a group left without one takes
/// a new id from `next_id` on. An id per view.
/// @throws std::invalid_argument if the two differ in length.
std::vector<int> StableIds(const std::vector<int>& groups, const std::vector<int>& previous, int next_id);

}  // namespace gazed::recognition
