#include "service/grpc/gaze_state_proto.h"

#include <string>

#include "common/units.h"
#include "robot_sim/robot_model.h"

namespace gazed {

void ToParamsProto(const GazeSnapshot& s, gaze::v1::GazeParams* out) {
  out->set_eye_trajectory_s(s.eye_trajectory_s);
  out->set_neck_trajectory_s(s.neck_trajectory_s);
  out->set_vor_gain(s.vor_gain);
}

void ToGazeStateProto(const GazeSnapshot& s, gaze::v1::GazeState* out) {
  out->set_time_s(s.time_s);
  for (int j = 0; j < sim::kHeadJointCount; ++j) {
    out->add_joint_name(std::string("head/") + sim::HeadJointName(static_cast<sim::HeadJoint>(j)));
    out->add_joint_position_rad(s.q[static_cast<size_t>(j)]);
  }
  out->set_mode(tracking::GazeModeName(s.mode));
  out->set_eyes_done(s.eyes_done);
  out->set_neck_done(s.neck_done);
  out->set_fixation_x(s.fixation_Torso.x());
  out->set_fixation_y(s.fixation_Torso.y());
  out->set_fixation_z(s.fixation_Torso.z());
  out->set_gaze_azimuth_deg(Deg(s.gaze.azimuth_rad));
  out->set_gaze_elevation_deg(Deg(s.gaze.elevation_rad));
  out->set_target(s.target);
  out->set_tracker_state(tracking::TrackerStateName(s.tracker_state));
  out->set_target_u(s.target_px.x);
  out->set_target_v(s.target_px.y);
  ToParamsProto(s, out->mutable_params());
}

}  // namespace gazed
