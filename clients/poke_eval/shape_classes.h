#pragma once

#include <string>
#include <vector>

namespace gazed::poke_eval {

/// One segmentation's shape (thesis figure 3-13): its area and second Hu moment.
struct ShapeSample {
  std::string label;  ///< which object it was (scoring only)
  int area_px = 0;
  double hu2 = 0;
};

/// Leave-one-out nearest-neighbour accuracy on (area, hu2), each scaled by its standard
/// deviation over `samples`; 0 for fewer than two.
double LeaveOneOutAccuracy(const std::vector<ShapeSample>& samples);

/// Prints per label the count, mean and spread of area and hu2, and the accuracy.
void PrintShapeClasses(const std::vector<ShapeSample>& samples);

}  // namespace gazed::poke_eval
