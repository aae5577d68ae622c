// Offline clustering of views and the stabilised ids of thesis 5.11, on colour signatures
// made to measure: two objects that share most of their colours, as the ten-object scene's
// red car and red block do.
#include "recognition/view_clusters.h"

#include <algorithm>

#include <gtest/gtest.h>

namespace gazed::recognition {
namespace {

// A view whose colours are `share` of hue bin `a` and the rest of bin `b` (at full saturation),
// with a little of the neighbouring bin so that views of one object differ.
cv::Mat Colours(int a, int b, double share, double jitter) {
  cv::Mat colour = cv::Mat::zeros(30, 16, CV_32FC1);
  colour.at<float>(a, 15) += static_cast<float>(share - jitter);
  colour.at<float>(a + 1, 15) += static_cast<float>(jitter);
  colour.at<float>(b, 15) += static_cast<float>(1 - share);
  return colour;
}

TEST(ViewClustersTest, ViewsGroupWithTheirNearestSoSameColouredObjectsStayApart) {
  // The block: all red. The car: red with a quarter blue. Any block view and any car view
  // are 0.75 alike, more than many views of one cube's sides; but each view's nearest are
  // of its own object.
  const std::vector<cv::Mat> views = {Colours(0, 20, 1.0, 0.02), Colours(0, 20, 0.75, 0.0),
                                            Colours(0, 20, 1.0, 0.05), Colours(0, 20, 0.75, 0.03),
                                            Colours(0, 20, 1.0, 0.08), Colours(0, 20, 0.75, 0.06),
                                            Colours(10, 12, 1.0, 0.0)};  // a green thing, like nothing else
  const std::vector<int> groups = ClusterViews(views);
  EXPECT_EQ(groups, (std::vector<int>{0, 1, 0, 1, 0, 1, 2}));
  // The order views came in does not matter.
  std::vector<cv::Mat> reversed(views.rbegin(), views.rend());
  std::vector<int> back = ClusterViews(reversed);
  std::reverse(back.begin(), back.end());
  for (size_t i = 0; i < views.size(); ++i) {
    for (size_t j = 0; j < views.size(); ++j) EXPECT_EQ(groups[i] == groups[j], back[i] == back[j]) << i << ", " << j;
  }
  ViewClusterOptions bad;
  bad.neighbours = 0;
  try {
    ClusterViews(views, bad);
    FAIL() << "bad options were taken";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("neighbours"), std::string::npos) << error.what();
  }
}

TEST(ViewClustersTest, AGroupKeepsTheIdMostOfItsViewsHadAndANewOneTakesTheNextFree) {
  // Enrolment filed views 0-3 under 5 (wrongly joining two objects) and 4 under 7; the
  // clustering finds three groups; view 5 is new.
  const std::vector<int> groups = {0, 0, 1, 1, 1, 2};
  const std::vector<int> previous = {5, 5, 5, 5, 7, -1};
  // Group 1 has two views of 5 and one of 7, group 0 two of 5: the tie goes to the first
  // group, so group 1 keeps 7, and the new view's group a new id.
  EXPECT_EQ(StableIds(groups, previous, 9), (std::vector<int>{5, 5, 7, 7, 7, 9}));
  EXPECT_EQ(StableIds({0, 0, 1}, {3, 3, 4}, 5), (std::vector<int>{3, 3, 4})) << "nothing moves if nothing changed";
  EXPECT_EQ(StableIds({0, 1}, {2, 2}, 6), (std::vector<int>{2, 6})) << "a split keeps one half under the old id";
  EXPECT_THROW(StableIds({0}, {}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::recognition
