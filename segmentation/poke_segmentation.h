#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "segmentation/colour_refinement.h"
#include "segmentation/min_cut.h"

namespace gazed::segmentation {

struct PokeSegmentationOptions {
  double significance = 5.0;  ///< apparent motion above this is motion, > 0
  int max_shift_px = 12;      ///< alignment search, each way, [0, 64]
  int arm_margin_px = 3;      ///< the aligned motion from before contact is widened by this, [0, 32]
  /// The arm's motion in the last frame before contact is what lies within this of its motion
  /// the frame before, carried on at its velocity, [0, 32].
  int arm_track_px = 2;
  /// Foreground allegiance of motion after contact that the motion before does not explain,
  /// > 0. In units of the cut's cost, about 17 per pixel of perimeter (figure 3-6's 16
  /// neighbours): a strip of evidence is worth enclosing, a lone speck (~55) is not.
  float object_weight = 20.0f;
  /// Background allegiance of a still pixel per unit of its texture, >= 0: a textured region
  /// that does not change is not moving (3.5). Texture is TextureStrength(), so an edge
  /// along which the object slides, which does not change either, is not texture.
  float texture_weight = 20.0f;
  double min_texture = 0.05;  ///< weaker texture counts for nothing, >= 0
  int roi_margin_px = 24;    ///< the cut runs on the evidence's box widened by this, [1, 256]
  /// Motion at an edge spreads either side of it (the edge's travel between frames, blur,
  /// JPEG), so the cut's edge is a few pixels off; the contact frame's colours move it.
  ColourRefinementOptions refine;
  /// The figure is filled out to its convex hull: a poke moves one rigid body, and a face
  /// the colour and shading of the table (the camouflaged cube's top) shows no motion.
  bool convex = true;
  int min_area_px = 40;      ///< a smaller figure is refused, >= 1
  double max_area_fraction = 0.25;  ///< of the image; a larger figure is refused, (0, 1]
  MinCutOptions cut;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// The apparent motion around one contact.
struct PokeMotion {
  /// Frames just before contact, oldest first, at least 2, each against the model of the
  /// frames before it (ApparentMotion::Update).
  std::vector<cv::Mat> before;
  /// The contact frame and the next (more are ignored), at least 1, the same way.
  std::vector<cv::Mat> after;
  cv::Mat still_rgb;    ///< the last frame before contact, CV_8UC3
  cv::Mat contact_rgb;  ///< the contact frame, CV_8UC3: the mask is of the object as it is in it
};

/// What one poke's before and after made of the scene.
struct PokeSegmentation {
  cv::Mat mask;             ///< CV_8UC1, 255 on the object, image size; empty if refused
  cv::Mat object_evidence;  ///< CV_8UC1, 255: motion after contact the arm's does not explain
  cv::Mat arm_evidence;     ///< CV_8UC1, 255: motion from before contact, aligned to after
  cv::Point arm_velocity;   ///< the arm's apparent motion per frame just before contact
  cv::Point after_shift;    ///< aligns the motion of the frame after contact to the contact frame's
  std::string refused;      ///< why there is no mask; empty if there is
};

/// Figure/ground from the motion around a contact (thesis 3.6, figure 3-8). The motion of
/// the contact frame and the next, aligned by the best translation, less where the arm went
/// (the motion from just before contact carried on a frame at the arm's velocity, found as
/// the best translation between the last two frames before: the arm, and unrelated motion
/// near it), seeds the object as it is in the contact frame; where the arm went seeds the
/// background, so the figure does not grow into the arm; still, textured pixels lean to
/// the background. A minimum cut (MinCutFigureGround) fills in the rest; the largest
/// connected region, holes filled, its edge moved to the contact frame's colour edges
/// (RefineByColour) and filled out to its convex hull, is the object. Refuses,
/// saying why, when nothing moved but the arm, when the figure is too small or too large,
/// or when it runs off the image.
/// @throws std::invalid_argument for too few or mismatched maps or invalid options.
PokeSegmentation SegmentPoke(const PokeMotion& motion, const PokeSegmentationOptions& options = {});

/// How textured each pixel of `rgb` (CV_8UC3) is in two directions at once: the square root of
/// the smaller eigenvalue of the grey image's gradient covariance over 3x3 (OpenCV's
/// cornerMinEigenVal, intensities in [0, 1]). CV_32FC1, about 0 on flat ground and along
/// straight edges, 0.1-0.5 in clutter.
cv::Mat TextureStrength(const cv::Mat& rgb);

/// Background allegiance of `rgb`'s still pixels (not in `moving`, CV_8UC1): texture_weight
/// times TextureStrength() where that is at least min_texture. CV_32FC1.
cv::Mat StillTextureAllegiance(const cv::Mat& rgb, const cv::Mat& moving, const PokeSegmentationOptions& options);

/// The 8-connected region of `figure` (CV_8UC1) holding the most of `seeds`, its holes
/// filled; empty (all zero) if no region holds a seed.
cv::Mat LargestSeededRegion(const cv::Mat& figure, const cv::Mat& seeds);

}  // namespace gazed::segmentation
