#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include "robot_sim/joint_servo.h"
#include "robot_sim/sea_joint.h"

namespace gazed::sim {

/// The seven head joints (thesis figure 2-4, simplified): neck pan and tilt, head tilt and
/// roll, one tilt for both eyes, and a pan for each eye.
enum class HeadJoint { kNeckPan, kNeckTilt, kHeadTilt, kHeadRoll, kEyeTilt, kLeftEyePan, kRightEyePan };
inline constexpr int kHeadJointCount = 7;

/// The six joints of an arm (thesis figure 2-2): a pair each for shoulder, elbow and
/// wrist/flipper. Angles are 0 with the arm hanging straight down.
enum class ArmJoint { kShoulderPitch, kShoulderRoll, kElbowYaw, kElbowPitch, kWristYaw, kWristPitch };
inline constexpr int kArmJointCount = 6;

enum class Arm { kLeft, kRight };
enum class Eye { kLeft, kRight };

/// Name as used in commands and errors: "neck_pan", "left_eye_pan", "shoulder_pitch"...
const char* HeadJointName(HeadJoint joint);
const char* ArmJointName(ArmJoint joint);
const char* ArmName(Arm arm);

/// Servo parameters and limits of each head joint: eyes fast and light, neck slow and heavy.
const JointServo::Options& HeadJointOptions(HeadJoint joint);
/// Series-elastic actuator parameters and limits of each arm joint (same for both arms).
const SeaJoint::Options& ArmJointOptions(ArmJoint joint);

/// A command the robot refuses (NaN, out of range, unknown joint), with the value, the
/// range and the joint it concerned. Nothing was changed.
class RobotCommandError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Checks a command against the joint's limits. @throws RobotCommandError naming the
/// joint, the value and the range ("head neck_tilt position: 2 rad is outside ...").
void CheckHeadPosition(HeadJoint joint, double q_rad);
void CheckHeadVelocity(HeadJoint joint, double v_rad_s);
/// `q_rad` (finite) moved into the joint's range: for controllers, whose references may
/// run a little past a limit.
double ClampHeadPosition(HeadJoint joint, double q_rad);
void CheckArmPosition(Arm arm, ArmJoint joint, double q_rad);
/// `q_rad` (finite) moved into the arm joint's range.
double ClampArmPosition(ArmJoint joint, double q_rad);
void CheckArmTorque(Arm arm, ArmJoint joint, double torque_nm);

/// Dimensions of the robot, metres, in the world frame (z up, x forward, torso at origin).
struct RobotGeometry {
  static constexpr double kNeckBaseHeight = 1.20;    ///< neck pan axis above the floor
  static constexpr double kShoulderHeight = 1.00;
  static constexpr double kShoulderOffset = 0.22;    ///< |y| of each shoulder
  static constexpr double kUpperArm = 0.28, kForearm = 0.28, kFlipper = 0.14;
  static constexpr double kEyeSeparation = 0.07;     ///< between the eye pan axes
};

}  // namespace gazed::sim
