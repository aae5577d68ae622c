#pragma once

#include <algorithm>
#include <string>

#include <opencv2/core/mat.hpp>

#include "recognition/object_recogniser.h"

namespace gazed::recognition {

struct EnrolmentOptions {
  /// A view joins a known object only if its colours are at least this alike to one of the
  /// object's views (histogram intersection), (0, 1].
  double min_colour_similarity = 0.5;
  /// ... and pair hashing finds that object on it with at least this confirmed score, > 0.
  /// Chosen on the eleven-object scene's dev views: at 20 or 40 more views join the wrong
  /// object (55% of views with their object's majority, against 63%).
  double min_score = 80;
  /// A view that pair hashing finds nothing known on (a side of the object not poked
  /// before) still joins the object whose colours are this alike to it, (0, 1].
  double min_colour_alone = 0.7;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// Online enrolment (thesis 5.8, 5.10): each poked view is first recognised; if a known
/// object is found on it (its centre on the view's mask) and the view's colours are like
/// that object's, the view joins it; failing that, it joins the object whose colours are
/// very like its own; otherwise it is a new object. No labels: a new thing poked is one
/// new object, not one per poke. Not thread-safe.
class ObjectEnrolment {
 public:
  /// `filter` must outlive the enrolment. @throws std::invalid_argument for bad options.
  explicit ObjectEnrolment(const OrientationFilter& filter, const EnrolmentOptions& options = {});

  /// Enrols a view (`rgb` CV_8UC3, `mask` its poked segmentation); returns its object's id
  /// (0, 1, ... in order of first enrolment).
  /// @throws std::invalid_argument as ObjectRecogniser::AddView.
  int Enrol(const cv::Mat& rgb, const cv::Mat& mask);
  /// Enters a view whose object was decided before (a view enrolled in an earlier run,
  /// re-entered with a newer filter), keeping its id. @throws std::invalid_argument as
  /// Enrol, or for a negative id.
  void Restore(int object, const cv::Mat& rgb, const cv::Mat& mask);
  /// A new object is given an id of at least `next`: ids of forgotten objects are not
  /// given again.
  void Reserve(int next) { objects_ = std::max(objects_, next); }
  /// Forgets `object`'s views; its id is not given again.
  void Forget(int object) { recogniser_.Forget(object); }

  /// One more than the highest id given or reserved.
  int objects() const { return objects_; }
  const EnrolmentOptions& options() const { return options_; }
  const ObjectRecogniser& recogniser() const { return recogniser_; }

 private:
  EnrolmentOptions options_;
  ObjectRecogniser recogniser_;
  int objects_ = 0;
};

}  // namespace gazed::recognition
