#include "recognition/object_enrolment.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"
#include "recognition/view_signature.h"

namespace gazed::recognition {

bool EnrolmentOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("min_colour_similarity", min_colour_similarity, 1e-9, 1.0);
  check.InRange("min_score", min_score, 1e-9, 1e9);
  check.InRange("min_colour_alone", min_colour_alone, 1e-9, 1.0);
  return check.Done(error);
}

ObjectEnrolment::ObjectEnrolment(const OrientationFilter& filter, const EnrolmentOptions& options)
    : options_(options), recogniser_(filter) {
  if (std::string why; !options.IsValid(&why)) throw std::invalid_argument("EnrolmentOptions: " + why);
}

int ObjectEnrolment::Enrol(const cv::Mat& rgb, const cv::Mat& mask) {
  const cv::Mat colour = ColourHistogram(rgb, mask);  // checks the view
  int object = -1;
  for (const Detection& d : recogniser_.Recognise(rgb)) {
    const cv::Point at(d.centre);
    if (d.votes < options_.min_score || !cv::Rect(0, 0, mask.cols, mask.rows).contains(at) || mask.at<uint8_t>(at) == 0) continue;
    if (recogniser_.ColourSimilarity(d.object, colour) >= options_.min_colour_similarity) {
      object = d.object;
      break;  // the best confirmed detection on the view
    }
  }
  // Not found by its edges (a side not seen before): the colours alone, if they are very alike.
  if (object < 0) {
    double best = options_.min_colour_alone;
    for (int known = 0; known < objects_; ++known) {
      const double similarity = recogniser_.ColourSimilarity(known, colour);
      if (similarity >= best) best = similarity, object = known;
    }
  }
  if (object < 0) object = objects_++;
  recogniser_.AddView(object, rgb, mask);
  return object;
}

void ObjectEnrolment::Restore(int object, const cv::Mat& rgb, const cv::Mat& mask) {
  if (object < 0) throw std::invalid_argument("ObjectEnrolment::Restore: object id " + std::to_string(object) + " < 0");
  recogniser_.AddView(object, rgb, mask);
  Reserve(object + 1);
}

}  // namespace gazed::recognition
