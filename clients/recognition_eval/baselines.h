#pragma once

#include <optional>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>
#include <opencv2/features2d.hpp>

namespace gazed::recognition_eval {

/// A baseline's answer for one image: which object, and where its centre is.
struct Guess {
  int object = -1;  ///< -1: none found
  cv::Point2f centre;
  double score = 0;
};

/// Swain and Ballard's colour indexing (1991): a hue-saturation histogram per object from
/// its views' masked pixels; an image is searched by histogram backprojection (the ratio of
/// the object's histogram to the image's, capped at 1), smoothed over the object's size,
/// and the object whose peak is highest wins. Not thread-safe.
class ColourHistogramBaseline {
 public:
  void AddView(int object, const cv::Mat& rgb, const cv::Mat& mask);
  Guess Find(const cv::Mat& rgb) const;

 private:
  struct Model {
    cv::Mat histogram;  // CV_32FC1, hue x saturation, the objects' pixels summed
    double area_px = 0; // mean over its views
    int views = 0;
  };
  std::vector<Model> models_;
};

/// Local features (OpenCV's ORB or SIFT) with RANSAC: each view's keypoints on its mask
/// are kept; an image's are matched to each view's (Lowe's ratio test), a similarity
/// transform is fitted by RANSAC, and the view with the most inliers names the object and
/// carries its mask's centroid into the image. Not thread-safe.
class FeatureBaseline {
 public:
  static FeatureBaseline Orb();
  static FeatureBaseline Sift();
  void AddView(int object, const cv::Mat& rgb, const cv::Mat& mask);
  Guess Find(const cv::Mat& rgb) const;

 private:
  FeatureBaseline(cv::Ptr<cv::Feature2D> features, int norm) : features_(std::move(features)), norm_(norm) {}
  struct Model {
    int object;
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
    cv::Point2f centre;
  };
  cv::Ptr<cv::Feature2D> features_;
  int norm_;  // how descriptors are compared: Hamming for ORB's bits, L2 for SIFT's
  std::vector<Model> models_;
};

}  // namespace gazed::recognition_eval
