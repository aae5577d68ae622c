#pragma once

#include <array>

namespace gazed::headpose {

/// One point of the generic 3D face: its index in the 68-point iBUG 300-W markup that
/// dlib's model predicts, and its position in millimetres in the head frame of
/// head_pose.h (x towards the subject's left, y down, z into the head), origin at the
/// nose tip.
struct GenericFacePoint {
  int landmark;
  double x;
  double y;
  double z;
};

// Our numbers, in millimetres: the proportions of the anthropometric face model of
// Martins and Batista (ISR Coimbra, "glAnthropometric3DModel"), scaled to 90 mm between
// the outer eye corners (an adult mean), moved to a nose tip we placed ourselves (a fifth
// of the way from the nostrils up to the eyes, 17 mm in front of the nostril wings) and
// rounded. Jaw-line points are left out: they are silhouette points, whose depth changes
// with the yaw.
inline constexpr std::array<GenericFacePoint, 14> kGenericFace = {{
    {17, -58, -39, 32},  // brow, outer end (image left at zero pose)
    {21, -11, -42, 11},  // brow, inner end
    {22, 11, -42, 11},
    {26, 58, -39, 32},
    {36, -45, -28, 36},  // eye, outer corner
    {39, -15, -27, 32},  // eye, inner corner
    {42, 15, -27, 32},
    {45, 45, -28, 36},
    {30, 0, 0, 0},      // nose tip
    {31, -17, 7, 17},   // nostril wings
    {35, 17, 7, 17},
    {48, -24, 36, 27},  // mouth corners
    {54, 24, 36, 27},
    {8, 0, 82, 35},  // chin, lowest point
}};

inline constexpr int kRightEyeOuter = 36;  // image left at zero pose
inline constexpr int kLeftEyeOuter = 45;
inline constexpr int kNoseTip = 30;
inline constexpr double kEyeOuterDistanceMm = 90;

}  // namespace gazed::headpose
