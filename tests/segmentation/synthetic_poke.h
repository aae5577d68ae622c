#pragma once

// A flipper (the arm's end) sweeps in from the left edge and pushes a square (the object)
// along: a poke drawn in 2-D, with camera noise, for the segmentation tests.
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "segmentation/region_features.h"

namespace gazed::segmentation::testing {

struct SyntheticPoke {
  cv::Scalar background{120, 110, 90};
  cv::Scalar object_colour{200, 60, 40};
  cv::Scalar arm_colour{60, 60, 70};
  bool textured_background = false;
  /// Spots of its own colour +-50 on the object (a label, a print): the rest of its face
  /// moves visibly, not only its leading and trailing edges.
  bool textured_object = true;
  bool with_object = true;
  cv::Rect object{170, 100, 40, 40};  ///< where it rests before contact
  int arm_y = 112, arm_thickness = 14, arm_length = 50;
  int speed_px = 6;    ///< the bar's tip moves this far a frame
  /// The object gives way this far the frame before the tip is seen to touch it (a real
  /// object's first slip, when the flipper has just met a face the camera cannot see).
  int gives_way_px = 0;
  int frames = 40;
  double noise_sigma = 2.0;

  /// The frame at which the tip first touches the object.
  int ContactFrame() const { return (object.x - 1) / speed_px + 1; }
  int Tip(int frame) const { return frame * speed_px; }
  cv::Rect ObjectAt(int frame) const {
    const int pushed = std::max(0, Tip(frame) - object.x);
    return object + cv::Point(std::max(pushed, frame >= ContactFrame() - 1 ? gives_way_px : 0), 0);
  }
  std::vector<cv::Mat> Render(unsigned seed = 1) const {
    cv::Mat base(240, 320, CV_8UC3, background);
    if (textured_background) {
      cv::RNG texture(99);
      for (int i = 0; i < 400; ++i) {
        const cv::Point p(texture.uniform(0, 320), texture.uniform(0, 240));
        cv::circle(base, p, texture.uniform(2, 9),
                   cv::Scalar(texture.uniform(40, 220), texture.uniform(40, 220), texture.uniform(40, 220)), cv::FILLED);
      }
    }
    cv::RNG rng(seed);
    std::vector<cv::Mat> out;
    for (int f = 0; f < frames; ++f) {
      cv::Mat frame = base.clone();
      if (with_object) Sprite().copyTo(frame(ObjectAt(f)));
      if (!Arm(f).empty()) DrawArm(frame, f);
      cv::Mat noise(frame.size(), CV_16SC3);
      rng.fill(noise, cv::RNG::NORMAL, 0, noise_sigma);
      cv::Mat noisy;
      frame.convertTo(noisy, CV_16SC3);
      noisy += noise;
      noisy.convertTo(frame, CV_8UC3);
      out.push_back(frame);
    }
    return out;
  }
  cv::Mat Sprite() const {
    cv::Mat sprite(object.size(), CV_8UC3, object_colour);
    if (!textured_object) return sprite;
    cv::RNG spots(5);
    for (int i = 0; i < 14; ++i) {
      const double shade = spots.uniform(-50.0, 50.0);
      cv::circle(sprite, {spots.uniform(0, object.width), spots.uniform(0, object.height)}, spots.uniform(2, 6),
                 object_colour + cv::Scalar(shade, shade, shade), cv::FILLED);
    }
    return sprite;
  }
  cv::Mat ObjectMask(int frame) const {
    cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
    cv::rectangle(mask, ObjectAt(frame), cv::Scalar(255), cv::FILLED);
    return mask;
  }
  // Bands across it, as a real arm's links and shading are: all of it shows when it moves.
  void DrawArm(cv::Mat& frame, int f) const {
    cv::rectangle(frame, Arm(f), arm_colour, cv::FILLED);
    for (int x = Tip(f) - arm_length + 4; x < Tip(f); x += 9) {
      const cv::Rect band = cv::Rect(x, arm_y, 4, arm_thickness) & cv::Rect(0, 0, 320, 240);
      if (!band.empty()) cv::rectangle(frame, band, arm_colour + cv::Scalar(70, 70, 70), cv::FILLED);
    }
  }
  cv::Rect Arm(int frame) const {
    return cv::Rect(Tip(frame) - arm_length, arm_y, arm_length, arm_thickness) & cv::Rect(0, 0, 320, 240);
  }
  cv::Mat ArmMask(int frame) const {
    cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
    if (!Arm(frame).empty()) cv::rectangle(mask, Arm(frame), cv::Scalar(255), cv::FILLED);
    return mask;
  }
};

}  // namespace gazed::segmentation::testing
