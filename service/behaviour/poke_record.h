#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "segmentation/region_features.h"

namespace gazed {

/// The poking actions of thesis 7.3, by how the flipper sweeps through the target; and
/// watching, where the robot strikes nothing and waits for someone else to (6.4).
enum class PokeAction { kSideTap, kBackSlap, kPullIn, kPushAway, kWatch };
/// Where a poke is; the last three are final.
enum class PokeStage { kFixating, kReaching, kWatching, kContact, kSegmenting, kDone, kFailed, kCancelled };

/// "side-tap", "back-slap", "pull-in", "push-away", "watch".
const char* PokeActionName(PokeAction action);
/// "fixating" ... "cancelled".
const char* PokeStageName(PokeStage stage);
std::optional<PokeAction> ParsePokeAction(const std::string& name);
std::optional<PokeStage> ParsePokeStage(const std::string& name);
inline bool IsFinal(PokeStage stage) { return stage >= PokeStage::kDone; }

/// One poke, in flight or finished: what the service returns, stores and publishes. The
/// result fields are set once the stage is kDone.
struct PokeRecord {
  uint64_t number = 0;  ///< id "pokes/<number>", from 1, never reused
  PokeStage stage = PokeStage::kFixating;
  std::string message;  ///< what it is doing, or why it failed
  PokeAction action = PokeAction::kSideTap;
  /// "robot", or "other": a manipulator the robot did not move (a person's hand), told by
  /// whether the robot was sweeping its arm at the time of contact.
  std::string who = "robot";
  double started_s = 0, finished_s = 0;  ///< robot clock; finished 0 while in flight
  int64_t created_unix_ms = 0;           ///< wall clock of the request

  Eigen::Vector3d target_Torso = Eigen::Vector3d::Zero();  ///< the fixated point, m
  std::string arm;      ///< "left" or "right": the robot's arm that struck; empty if it did not
  double contact_s = 0;  ///< robot clock of the contact frame
  segmentation::RegionFeatures features;  ///< of the mask
  cv::Mat mask, manipulator_mask;   ///< CV_8UC1, 255 inside; the manipulator's may be empty
  cv::Mat before_rgb, contact_rgb;  ///< CV_8UC3 RGB
  /// CV_8UC1: 255 where the object's motion seeded the figure, 128 where the arm's seeded
  /// the ground (figure 3-11's middle panel).
  cv::Mat evidence;
  double segment_ms = 0;  ///< wall time from the frame after contact to the mask
  double cycle_s = 0;     ///< robot time from the request to the arm back at rest

  std::string id() const { return "pokes/" + std::to_string(number); }
};

/// The number in an id "pokes/<n>"; nullopt for anything else.
std::optional<uint64_t> ParsePokeId(const std::string& id);

}  // namespace gazed
