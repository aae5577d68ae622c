#pragma once

// Synthetic images for the flat-track tests, drawn with OpenCV.

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace gazed::headpose::testing {

/// Blurred uniform noise: trackable texture, CV_8UC1, grey levels in [lo, hi].
inline cv::Mat Texture(cv::Size size, int lo, int hi, double blur, uint64_t seed) {
  cv::Mat noise(size, CV_8UC1);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), blur);
  cv::normalize(noise, noise, lo, hi, cv::NORM_MINMAX);
  return noise;
}

/// A cartoon face, upright, `half_width` px across: skin ellipse with mild texture, two
/// dark eyes at 0.42 of the height, brows, a nose line and a mouth. `feature_shift` moves
/// the features sideways by that fraction of the half-width (as a turned head would).
/// Returns RGB; `mask` gets the face ellipse.
inline cv::Mat FaceSprite(int half_width, double feature_shift, cv::Mat& mask, uint64_t seed) {
  const int w = 2 * half_width, h = static_cast<int>(2.6 * half_width);
  const cv::Point2f c(w / 2.f, h / 2.f);
  cv::Mat grey = Texture({w, h}, 150, 210, 1.0, seed);
  const float dx = static_cast<float>(feature_shift * half_width);
  const float eye_y = 0.42f * h, eye_dx = 0.38f * half_width;
  const cv::Size eye(std::max(2, half_width / 7), std::max(2, half_width / 11));
  for (float side : {-1.f, 1.f}) {
    cv::ellipse(grey, cv::Point2f(c.x + dx + side * eye_dx, eye_y), eye, 0, 0, 360, cv::Scalar(40), cv::FILLED);
    cv::line(grey, cv::Point2f(c.x + dx + side * eye_dx - eye.width, eye_y - 2.2f * eye.height),
             cv::Point2f(c.x + dx + side * eye_dx + eye.width, eye_y - 2.4f * eye.height), cv::Scalar(90), 2);
  }
  cv::line(grey, cv::Point2f(c.x + dx, eye_y + 0.1f * h), cv::Point2f(c.x + dx, eye_y + 0.25f * h), cv::Scalar(120), 2);
  cv::ellipse(grey, cv::Point2f(c.x + dx, 0.76f * h), cv::Size(half_width / 3, half_width / 12), 0, 0, 360,
              cv::Scalar(90), cv::FILLED);
  cv::Mat rgb;
  cv::merge(std::vector<cv::Mat>{grey, grey * 0.8, grey * 0.62}, rgb);  // skin tone
  mask = cv::Mat::zeros(h, w, CV_8UC1);
  cv::ellipse(mask, cv::RotatedRect(c, cv::Size2f(w - 2.f, h - 2.f), 0), cv::Scalar(255), cv::FILLED);
  return rgb;
}

/// Pastes `sprite` (with `mask`) into `frame` centred at `centre`, rotated clockwise by
/// `roll_deg`.
inline void Paste(cv::Mat& frame, const cv::Mat& sprite, const cv::Mat& mask, cv::Point2f centre, double roll_deg) {
  cv::Mat m = cv::getRotationMatrix2D(cv::Point2f(sprite.cols / 2.f, sprite.rows / 2.f), -roll_deg, 1.0);
  m.at<double>(0, 2) += centre.x - sprite.cols / 2.0;
  m.at<double>(1, 2) += centre.y - sprite.rows / 2.0;
  cv::Mat warped, warped_mask;
  cv::warpAffine(sprite, warped, m, frame.size());
  cv::warpAffine(mask, warped_mask, m, frame.size(), cv::INTER_NEAREST);
  warped.copyTo(frame, warped_mask);
}

/// A person: textured torso below a face sprite, over a textured grey background.
inline cv::Mat PersonFrame(const cv::Mat& background, const cv::Mat& shirt, const cv::Mat& face,
                           const cv::Mat& face_mask, cv::Point2f head_centre, double roll_deg) {
  cv::Mat frame = background.clone();
  const int hw = face.cols / 2;
  const cv::Point torso_tl(static_cast<int>(head_centre.x) - 2 * hw, static_cast<int>(head_centre.y + 0.6 * face.rows));
  const cv::Rect torso = cv::Rect(torso_tl, shirt.size()) & cv::Rect(0, 0, frame.cols, frame.rows);
  shirt(cv::Rect(0, 0, torso.width, torso.height)).copyTo(frame(torso));
  const cv::Rect neck(static_cast<int>(head_centre.x - 0.4 * hw), static_cast<int>(head_centre.y + 0.3 * face.rows),
                      static_cast<int>(0.8 * hw), static_cast<int>(0.35 * face.rows));
  frame(neck & cv::Rect(0, 0, frame.cols, frame.rows)).setTo(cv::Scalar(170, 130, 100));
  Paste(frame, face, face_mask, head_centre, roll_deg);
  return frame;
}

}  // namespace gazed::headpose::testing
