#include "headpose/two_layer_model.h"

#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"

namespace gazed::headpose {
namespace {

cv::Mat Shifted(const cv::Mat& img, cv::Point d) {
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, d.x, 0, 1, d.y);
  cv::Mat out;
  cv::warpAffine(img, out, m, img.size(), cv::INTER_NEAREST, cv::BORDER_REPLICATE);
  return out;
}

}  // namespace

cv::Mat LargestBlob(const cv::Mat& mask) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  cv::Mat out = cv::Mat::zeros(mask.size(), CV_8UC1);
  int best = -1;
  double best_area = 0;
  for (int i = 0; i < static_cast<int>(contours.size()); ++i) {
    const double area = cv::contourArea(contours[i]);
    if (area > best_area) best_area = area, best = i;
  }
  if (best >= 0) cv::drawContours(out, contours, best, cv::Scalar(255), cv::FILLED);
  return out;
}

bool TwoLayerOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("diff_threshold", diff_threshold, 0, 255);
  check.Positive("min_blob_area", min_blob_area);
  check.AtLeast("search_radius", search_radius, 0);
  check.InRange("layer_margin", layer_margin, 0, 255);
  check.Positive("detect_span", detect_span);
  return check.Done(error);
}

TwoLayerModel::TwoLayerModel(const TwoLayerOptions& options) : options_(options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("two-layer model options: " + error);
}

void TwoLayerModel::Reset() {
  prev_.release();
  history_.clear();
  body_mask_.release();
  has_body_ = false;
  motion_ = {0, 0};
}

void TwoLayerModel::FollowCamera(const cv::Mat& cur, const CameraMotion& camera) {
  if (IsStill(camera, cur.size())) return;
  prev_ = WarpOnto(prev_, cur, camera);
  for (cv::Mat& frame : history_) frame = WarpOnto(frame, cur, camera);
  if (!has_body_) return;
  body_mask_ = WarpMask(body_mask_, camera);
  body_box_ = cv::boundingRect(body_mask_);
}

void TwoLayerModel::Update(const cv::Mat& gray, const CameraMotion& camera) {
  cv::Mat cur;
  cv::GaussianBlur(gray, cur, cv::Size(5, 5), 1.2);
  if (prev_.empty() || prev_.size() != cur.size()) {
    prev_ = cur;
    history_.assign(1, cur);
    body_mask_ = cv::Mat::zeros(cur.size(), CV_8UC1);
    has_body_ = false;
    return;
  }
  FollowCamera(cur, camera);
  if (!has_body_) {
    // Differencing across a few frames: a head that mostly turns moves little per frame.
    history_.push_back(cur);
    if (static_cast<int>(history_.size()) > options_.detect_span) history_.pop_front();
    cv::Mat diff, moving;
    cv::absdiff(cur, history_.front(), diff);
    cv::threshold(diff, moving, options_.diff_threshold, 255, cv::THRESH_BINARY);
    cv::morphologyEx(moving, moving, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {15, 15}));
    StartBody(moving);
    if (has_body_) history_.clear();
  } else {
    TrackBody(cur);
    AssignLayers(cur);
  }
  prev_ = cur;
}

void TwoLayerModel::StartBody(const cv::Mat& moving) {
  cv::Mat blob = LargestBlob(moving);
  if (cv::countNonZero(blob) < options_.min_blob_area) return;
  body_mask_ = blob;
  body_box_ = cv::boundingRect(blob);
  has_body_ = true;
  motion_ = {0, 0};
}

void TwoLayerModel::TrackBody(const cv::Mat& cur) {
  // The template is the body's bounding box in the previous frame, searched for nearby.
  const cv::Rect frame(0, 0, cur.cols, cur.rows);
  const int r = options_.search_radius;
  const cv::Rect templ_box = body_box_ & frame;
  const cv::Rect search = cv::Rect(templ_box.x - r, templ_box.y - r, templ_box.width + 2 * r,
                                   templ_box.height + 2 * r) & frame;
  motion_ = {0, 0};
  if (templ_box.area() == 0 || search.width <= templ_box.width || search.height <= templ_box.height) return;
  cv::Mat score;
  cv::matchTemplate(cur(search), prev_(templ_box), score, cv::TM_SQDIFF, body_mask_(templ_box));
  cv::Point best;
  cv::minMaxLoc(score, nullptr, nullptr, &best);
  motion_ = best + search.tl() - templ_box.tl();
}

void TwoLayerModel::AssignLayers(const cv::Mat& cur) {
  cv::Mat err_bg, err_body, body_better, bg_better;
  cv::absdiff(cur, prev_, err_bg);
  cv::absdiff(cur, Shifted(prev_, motion_), err_body);
  cv::Mat body_plus, bg_plus;
  cv::add(err_body, cv::Scalar(options_.layer_margin), body_plus);
  cv::add(err_bg, cv::Scalar(options_.layer_margin), bg_plus);
  cv::compare(body_plus, err_bg, body_better, cv::CMP_LT);
  cv::compare(bg_plus, err_body, bg_better, cv::CMP_LT);
  // Ambiguous pixels (textureless, or explained by neither) keep the layer they had,
  // carried along with the body.
  cv::Mat mask = Shifted(body_mask_, motion_);
  mask.setTo(255, body_better);
  mask.setTo(0, bg_better);
  // Closing joins the edges of textureless parts, whose insides the hole filling takes in.
  cv::morphologyEx(mask, mask, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3}));
  cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {11, 11}));
  body_mask_ = LargestBlob(mask);
  if (cv::countNonZero(body_mask_) < options_.min_blob_area / 2) {
    has_body_ = false;
    body_mask_.setTo(0);
    return;
  }
  body_box_ = cv::boundingRect(body_mask_);
}

}  // namespace gazed::headpose
