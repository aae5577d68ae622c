#pragma once

#include <string>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

#include "gaze_msgs/msg/GazeState.h"
#include "tracking/gaze_controller.h"
#include "tracking/gaze_geometry.h"
#include "tracking/head_geometry.h"
#include "tracking/tracker.h"

namespace gazed {

/// The gaze now: joints, controller and tracker.
struct GazeSnapshot {
  double time_s = 0;
  tracking::JointAngles q{};
  tracking::GazeMode mode = tracking::GazeMode::kHold;
  bool eyes_done = true, neck_done = true;
  Eigen::Vector3d fixation_Torso = Eigen::Vector3d::Zero();
  tracking::GazeDirection gaze;  ///< the left eye's optical axis
  std::string target;
  tracking::TrackerState tracker_state = tracking::TrackerState::kIdle;
  cv::Point2d target_px;
  double eye_trajectory_s = 0, neck_trajectory_s = 0, vor_gain = 0;
};

/// `s` as the DDS GazeState on rt/gazed/gaze/state, stamped `stamp_ns`: head joints named
/// "head/<joint>", angles of gaze in degrees, the fixation in the torso frame. gRPC's
/// GazeState (service/grpc/gaze_state_proto.h) carries the same fields, by the same names.
gaze_msgs::msg::GazeState ToGazeStateMessage(const GazeSnapshot& s, int64_t stamp_ns);

}  // namespace gazed
