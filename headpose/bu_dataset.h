#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "headpose/head_pose.h"

namespace gazed::headpose {

/// The Boston University head-tracking set (La Cascia, Sclaroff and Athitsos 2000), the
/// one thesis 8.7.2 evaluates on: per sequence NAME.avi (320x240, 200 frames, 30 Hz) and
/// NAME.dat, Flock-of-Birds ground truth, one whitespace-separated row per sample:
///
///   column 1: frame stamp   2-4: position x, y, z   5: roll   6: yaw   7: pitch (degrees)
///
/// Columns 5-7 are the order the best public BU evaluation reads them (OpenFace's
/// calcBUerror.m takes columns [7 6 5] as pitch, yaw, roll and drops the first row, so a
/// file holds one row before the first frame); columns 1-4 are not used by the
/// evaluation. The signs: that evaluation flips its tracker's yaw and roll (camera frame,
/// as ours) to match the files, so BU yaw and roll are the negatives of ours and pitch is
/// the same. The real files could not be checked here; the generator writes this layout.
struct BuPoseRow {
  double stamp = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  EulerDeg angles;  ///< in our convention (head_pose.h), converted on reading and writing
};

struct BuSequence {
  std::string name;        ///< e.g. "jam1"
  std::string video_path;  ///< NAME.avi
  std::string truth_path;  ///< NAME.dat
};

/// The 45 names of the real set: jam1..jam9, jim1..9, llm1..9, ssm1..9, vam1..9.
std::vector<std::string> BuSequenceNames();

/// Every NAME.avi in `dir` with a NAME.dat beside it, sorted by name.
/// @throws std::runtime_error if `dir` is not a readable directory or holds no sequence.
std::vector<BuSequence> ListBuSequences(const std::string& dir);

/// Reads a .dat file; with `frames` > 0, returns exactly one row per video frame: a file of
/// frames + 1 rows loses its first (the sample before the video), one of `frames` rows is
/// taken as it is.
/// @throws std::runtime_error naming the file and line for a short, non-numeric or
/// non-finite row, or a row count that fits neither.
std::vector<BuPoseRow> ReadBuTruth(const std::string& path, int frames = 0);

/// Writes `rows` in the layout above, preceded by a copy of the first row stamped 0 (the
/// sample before the video), so a reader dropping the first row sees one row per frame.
/// @throws std::runtime_error if the file cannot be written completely.
void WriteBuTruth(const std::string& path, const std::vector<BuPoseRow>& rows);

}  // namespace gazed::headpose
