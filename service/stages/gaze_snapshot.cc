#include "service/stages/gaze_snapshot.h"

#include "common/units.h"
#include "robot_sim/robot_model.h"
#include "service/dds/dds_messages.h"

namespace gazed {

gaze_msgs::msg::GazeState ToGazeStateMessage(const GazeSnapshot& s, int64_t stamp_ns) {
  gaze_msgs::msg::GazeState m;
  m.header().stamp(ToStamp(stamp_ns));
  m.header().frame_id("torso");
  for (int j = 0; j < sim::kHeadJointCount; ++j) {
    m.joint_name().push_back(std::string("head/") + sim::HeadJointName(static_cast<sim::HeadJoint>(j)));
    m.joint_position().push_back(s.q[static_cast<size_t>(j)]);
  }
  m.mode(tracking::GazeModeName(s.mode));
  m.eyes_done(s.eyes_done);
  m.neck_done(s.neck_done);
  m.fixation_x(s.fixation_Torso.x());
  m.fixation_y(s.fixation_Torso.y());
  m.fixation_z(s.fixation_Torso.z());
  m.gaze_azimuth_deg(Deg(s.gaze.azimuth_rad));
  m.gaze_elevation_deg(Deg(s.gaze.elevation_rad));
  m.target(s.target);
  m.tracker_state(tracking::TrackerStateName(s.tracker_state));
  m.target_u(s.target_px.x);
  m.target_v(s.target_px.y);
  return m;
}

}  // namespace gazed
