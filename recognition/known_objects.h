#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "recognition/object_enrolment.h"
#include "recognition/orientation_catalog.h"
#include "recognition/orientation_filter.h"

namespace gazed::recognition {

/// What the robot can recognise at one moment (thesis 5.8): the orientation filter built
/// on the catalog of the time and the objects enrolled through it, which must use that one
/// filter. Made whole on one thread, then only read, so it is shared between threads as a
/// std::shared_ptr<const KnownObjects> and replaced, not changed, when a poke teaches
/// something new.
class KnownObjects {
 public:
  /// @throws std::invalid_argument for bad options.
  /// `steered`: the steerable filter's teaching for what `catalog` has not seen
  /// (LearnSteered, OrientationFilter); empty for none.
  explicit KnownObjects(const OrientationCatalog& catalog, const OrientationCatalog& steered = {},
                        const EnrolmentOptions& options = {});
  KnownObjects(const KnownObjects&) = delete;
  KnownObjects& operator=(const KnownObjects&) = delete;

  ObjectEnrolment& enrolment() { return enrolment_; }
  const ObjectEnrolment& enrolment() const { return enrolment_; }

  /// Objects with views (ids may run higher: see ObjectEnrolment::objects).
  size_t size() const { return enrolment_.recogniser().objects(); }
  /// The known objects in `rgb` (CV_8UC3), best first (ObjectRecogniser::Recognise).
  std::vector<Detection> Recognise(const cv::Mat& rgb) const { return enrolment_.recogniser().Recognise(rgb); }
  /// Of `found` (in `rgb`'s pixels), the one whose segmentation comes nearest `px`, within
  /// `within_px` (a fixation on an object's edge may fall just outside its filled regions);
  /// the best of equally near. None if no detection's mask comes that near.
  static std::optional<Detection> At(const std::vector<Detection>& found, cv::Point px, int within_px = 4);

 private:
  OrientationFilter filter_;
  ObjectEnrolment enrolment_;
};

}  // namespace gazed::recognition
