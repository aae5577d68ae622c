// robot-sim: the simulated robot as its own process, serving the Robot interface over DDS
// (rt/robot/<eye>/image_raw, rt/robot/state; commands on rt/robot/joint_command), so gazed
// with camera.source = remote drives it from another process or host. Takes gazed's
// flags and keys (robot.scene, sim.mode, camera.*, dds.*). Runs until SIGINT/SIGTERM.
#include <cstdio>
#include <thread>

#include "gaze_msgs/msg/JointCommandPubSubTypes.h"
#include "gaze_msgs/msg/RobotStatePubSubTypes.h"
#include "service/app/command_line.h"
#include "service/base/log.h"
#include "service/base/pacer.h"
#include "service/base/shutdown_signals.h"
#include "service/camera/frame_loop.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/dds_participant.h"
#include "service/dds/publishers.h"
#include "service/dds/topics.h"
#include "service/robot/robot_messages.h"
#include "service/robot/sim_robot.h"

namespace {

constexpr double kStateRateHz = 500;

// Serves `robot` on `dds` until destroyed: eye frames, state at kStateRateHz, joint commands.
class RobotServer {
 public:
  RobotServer(gazed::SimRobot& robot, gazed::DdsParticipant& dds, const gazed::Config& config)
      : robot_(robot),
        board_({{robot.description(), config.camera.width, config.camera.height, config.camera.rate_hz,
                 gazed::RobotImageTopic("left_eye"), "left_eye_optical_frame"},
                {robot.description(), config.camera.width, config.camera.height, config.camera.rate_hz,
                 gazed::RobotImageTopic("right_eye"), "right_eye_optical_frame"}},
               config.dds.domain, robot.description()),
        state_writer_(dds, gazed::kRobotStateTopic, gazed::StatusWriterQos()),
        command_reader_(dds, gazed::kJointCommandTopic, gazed::CommandReaderQos()) {
    for (const char* eye : {"left_eye", "right_eye"}) {
      publishers_.push_back(std::make_unique<gazed::FramePublisher>(
          dds, gazed::RobotImageTopic(eye), std::string(eye) + "_optical_frame", gazed::RobotPoseTopic(eye)));
    }
    for (int e = 0; e < 2; ++e) {
      gazed::FramePublisher* publisher = publishers_[e].get();
      loops_.push_back(std::make_unique<gazed::FrameLoop>(
          e == 0 ? "left_eye" : "right_eye", e, robot.EyeSource(static_cast<gazed::sim::Eye>(e)), board_,
          std::vector<gazed::FrameLoop::Sink>{[publisher](const gazed::Frame& f) { publisher->Publish(f); }}));
      loops_.back()->Start();
    }
    state_thread_ = std::jthread([this](std::stop_token stop) {
      gazed::Pacer pacer(kStateRateHz);
      while (pacer.WaitNextTick(stop)) {
        auto message = gazed::ToRobotStateMessage(robot_.State());
        state_writer_.Write(message);
      }
    });
    command_thread_ = std::jthread([this](std::stop_token stop) {
      gaze_msgs::msg::JointCommand command;
      while (!stop.stop_requested()) {
        if (!command_reader_.Take(0.1, &command)) continue;
        try {
          gazed::ApplyJointCommand(command, robot_);
        } catch (const std::exception& error) {
          GAZED_LOG(Warn) << "joint command refused: " << error.what();
        }
      }
    });
  }

 private:
  gazed::SimRobot& robot_;
  gazed::StatusBoard board_;
  gazed::TypedWriter<gaze_msgs::msg::RobotStatePubSubType> state_writer_;
  gazed::TypedReader<gaze_msgs::msg::JointCommandPubSubType> command_reader_;
  std::vector<std::unique_ptr<gazed::FramePublisher>> publishers_;
  std::vector<std::unique_ptr<gazed::FrameLoop>> loops_;
  std::jthread state_thread_, command_thread_;  // joined first, on destruction
};

}  // namespace

int main(int argc, char** argv) {
  const sigset_t signals = gazed::BlockShutdownSignals();
  try {
    const gazed::GazedCommand command =
        gazed::ParseGazedCommandLine(std::vector<std::string>(argv + 1, argv + argc));
    if (command.action == gazed::GazedCommand::Action::kHelp) {
      std::printf("usage: robot-sim [gazed's flags]: serves the simulated robot over DDS\n\n%s",
                  gazed::GazedUsage().c_str());
      return 0;
    }
    const gazed::Config& config = command.config;
    gazed::SetLogLevel(config.log_level);
    gazed::SimRobot robot(config.sim, config.camera);
    gazed::DdsOptions dds_options = config.dds;
    dds_options.name = "robot-sim";
    gazed::DdsParticipant dds(dds_options);
    RobotServer server(robot, dds, config);
    GAZED_LOG(Info) << "robot-sim serving " << robot.description() << " on " << dds.transport_summary();
    GAZED_LOG(Info) << "robot-sim stopping on " << gazed::WaitForShutdownSignal(signals);
  } catch (const gazed::ConfigError& error) {
    std::fprintf(stderr, "robot-sim: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "robot-sim: %s\n", error.what());
    return 1;
  }
  return 0;
}
