#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "clients/poke_eval/poke_scenes.h"
#include "robot_sim/robot_model.h"

namespace gazed::poke_eval {

/// Poking actions (thesis 7.3) by the direction the flipper sweeps. The pull-in is not
/// here: sim::ScriptedPoke's straight path to behind the object sweeps through it first.
enum class PokeAction { kPushAway, kSideTapLeft, kSideTapRight };
inline constexpr int kPokeActions = 3;
const char* PokeActionName(PokeAction action);

/// Who strikes: one of the robot's arms, or the person's hand across the table
/// (thesis 6.4), which sweeps the same three ways (its push is towards the robot).
enum class Poker { kRobot, kPerson };
const char* PokerName(Poker poker);
/// @throws std::invalid_argument naming the choices.
Poker ParsePoker(const std::string& name);

struct RecordingOptions {
  double frame_period_s = 0.03;  ///< the left eye is rendered this often
  double noise_sigma = 2.0;      ///< camera noise, grey levels per channel
  int jpeg_quality = 90;         ///< each frame goes through JPEG, as a network camera's do; 0: not
  double settle_s = 0.8;         ///< the head fixates the target this long before the poke
};

/// One poke of a simulated robot, as its left eye saw it, with the truth to score it.
struct RecordedPoke {
  PokeAction action = PokeAction::kPushAway;
  std::vector<cv::Mat> rgb;        ///< CV_8UC3 RGB frames, noised: what perception sees
  std::vector<cv::Mat> truth_ids;  ///< CV_16UC1 per frame: scoring only
  /// The first frame in which the target has moved (scoring only); -1 if it never did.
  int truth_contact = -1;
  uint16_t target_id = 0, arm_id = 0;  ///< truth ids of the target and the poking arm or hand
  double sim_s = 0;                    ///< sim time the poke took
};

/// Runs poke `scene` with `action` on a fresh simulated world: the head turns to fixate the
/// target (from the simulator's truth and the robot's head model: the evaluation stands in
/// for the attention and tracking that bring the target to the fovea in the service), is
/// held still, and the arm on the side the sweep comes from strikes it (sim::ScriptedPoke), or the
/// person's hand does (sim::SimWorld::PersonPoke); the left eye is rendered every
/// frame_period_s.
/// @throws sim::SceneError or std::runtime_error if the world or the cameras cannot be made.
RecordedPoke RecordPoke(const PokeScene& scene, PokeAction action, Poker poker, const RecordingOptions& options,
                        uint32_t seed);

}  // namespace gazed::poke_eval
