#include "clients/gazectl_args.h"

#include <gtest/gtest.h>

namespace gazectl {
namespace {

std::string ErrorOf(const std::vector<std::string>& argv) {
  try {
    ParseArgs(argv);
  } catch (const UsageError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(GazectlArgsTest, GlobalFlagsThenVerb) {
  const Args args = ParseArgs({"--address", "127.0.0.1:6000", "--domain", "12", "--timeout",
                               "0.5", "watch", "frames", "--count", "3"});
  EXPECT_EQ(args.address, "127.0.0.1:6000");
  EXPECT_EQ(args.domain, 12);
  EXPECT_DOUBLE_EQ(args.timeout_s, 0.5);
  EXPECT_EQ(args.verb, "watch");
  EXPECT_EQ(args.dds_interface, "127.0.0.1");
  const Args remote = ParseArgs({"--dds-interface", "10.0.0.1", "--dds-peers", "10.0.0.2,10.0.0.3",
                                 "status"});
  EXPECT_EQ(remote.dds_interface, "10.0.0.1");
  EXPECT_EQ(remote.dds_peers, (std::vector<std::string>{"10.0.0.2", "10.0.0.3"}));
  const WatchFramesArgs watch = ParseWatchFramesArgs(args.rest);
  EXPECT_EQ(watch.count, 3);
  EXPECT_EQ(watch.camera, "left_eye");
}

TEST(GazectlArgsTest, Errors) {
  EXPECT_EQ(ErrorOf({}), "no verb given");
  EXPECT_EQ(ErrorOf({"--domain", "233", "status"}), "--domain: '233' is not a whole number in [0, 232]");
  EXPECT_EQ(ErrorOf({"--timeout", "nan", "status"}),
            "--timeout: 'nan' is not a number in [0.001, 3600]");
  EXPECT_EQ(ErrorOf({"--address", "x", "status"}),
            "--address: 'x' is not a HOST:PORT address with a port in [1, 65535], e.g. "
            "127.0.0.1:50051");
  EXPECT_EQ(ErrorOf({"--dds-peers", "robot", "status"}),
            "--dds-peers: 'robot' is not an IPv4 address such as 192.168.1.20");
  EXPECT_EQ(ErrorOf({"--verbose", "status"}), "unknown option '--verbose'");
  EXPECT_EQ(ErrorOf({"--domain"}), "--domain needs a value");
  EXPECT_EQ(ErrorOf({"-v", "status"}), "unknown option '-v'");
  EXPECT_THROW(ParseWatchFramesArgs({"frames", "--count", "0"}), UsageError);
  EXPECT_THROW(ParseWatchFramesArgs({"frames", "--fps", "3"}), UsageError);
}

TEST(GazectlArgsTest, HeadPose) {
  const HeadPoseArgs latest = ParseHeadPoseArgs({});
  EXPECT_EQ(latest.camera, "");
  EXPECT_EQ(latest.follow, 0);
  const HeadPoseArgs follow = ParseHeadPoseArgs({"--camera", "left_eye", "--follow", "30"});
  EXPECT_EQ(follow.camera, "left_eye");
  EXPECT_EQ(follow.follow, 30);
  EXPECT_THROW(ParseHeadPoseArgs({"--follow", "-1"}), UsageError);
  EXPECT_THROW(ParseHeadPoseArgs({"--follow"}), UsageError);
  EXPECT_THROW(ParseHeadPoseArgs({"--rate", "3"}), UsageError);
}

TEST(GazectlArgsTest, LookGazeAndWatchGaze) {
  const LookArgs direction = ParseLookArgs({"--elevation", "-5", "--azimuth", "20"});
  EXPECT_EQ(direction.kind, LookArgs::Kind::kDirection);
  EXPECT_EQ(direction.a, 20);
  EXPECT_EQ(direction.b, -5);
  const LookArgs pixel = ParseLookArgs({"--pixel", "160", "120.5"});
  EXPECT_EQ(pixel.kind, LookArgs::Kind::kPixel);
  EXPECT_EQ(pixel.b, 120.5);
  EXPECT_EQ(ParseLookArgs({"--object", "target-3"}).object, "target-3");
  EXPECT_THROW(ParseLookArgs({}), UsageError);
  EXPECT_THROW(ParseLookArgs({"--azimuth", "20"}), UsageError);
  EXPECT_THROW(ParseLookArgs({"--azimuth", "nan", "--elevation", "0"}), UsageError);
  EXPECT_THROW(ParseLookArgs({"--azimuth", "1", "--azimuth", "2"}), UsageError);
  EXPECT_THROW(ParseLookArgs({"--pixel", "1"}), UsageError);

  const GazeArgs set = ParseGazeArgs({"--vor-gain", "0.9", "--eye-time", "0.3"});
  EXPECT_EQ(set.vor_gain, 0.9);
  EXPECT_EQ(set.eye_time_s, 0.3);
  EXPECT_FALSE(set.neck_time_s.has_value());
  EXPECT_THROW(ParseGazeArgs({"--vor-gain"}), UsageError);
  EXPECT_THROW(ParseGazeArgs({"--gain", "1"}), UsageError);

  EXPECT_EQ(ParseWatchGazeCount({"gaze"}), 0);
  EXPECT_EQ(ParseWatchGazeCount({"gaze", "--count", "7"}), 7);
  EXPECT_THROW(ParseWatchGazeCount({"gaze", "--count", "0"}), UsageError);
  EXPECT_THROW(ParseWatchGazeCount({"gaze", "--timeout", "3"}), UsageError);
}

TEST(GazectlArgsTest, SimStepsOrFrames) {
  EXPECT_EQ(ParseSimArgs({"time"}).action, "time");
  EXPECT_EQ(ParseSimArgs({"reset"}).action, "reset");
  const SimArgs steps = ParseSimArgs({"step", "33"});
  EXPECT_EQ(steps.action, "step");
  EXPECT_EQ(steps.steps, 33u);
  EXPECT_EQ(steps.frames, 0u);
  const SimArgs frames = ParseSimArgs({"step", "--frames", "3"});
  EXPECT_EQ(frames.steps, 0u);
  EXPECT_EQ(frames.frames, 3u);
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {}, {"fly"}, {"time", "now"}, {"step"}, {"step", "0"}, {"step", "100001"}, {"step", "1.5"},
           {"step", "--frames"}, {"step", "--frames", "0"}, {"step", "--steps", "3"}, {"person-poke"},
           {"person-poke", "--direction", "90"}, {"person-poke", "car", "--direction", "east"}}) {
    EXPECT_THROW(ParseSimArgs(bad), UsageError) << ::testing::PrintToString(bad);
  }
  const SimArgs person = ParseSimArgs({"person-poke", "car", "--direction", "90"});
  EXPECT_EQ(person.action, "person-poke");
  EXPECT_EQ(person.object, "car");
  EXPECT_EQ(person.direction_deg, 90.0);
  EXPECT_FALSE(ParseSimArgs({"person-poke", "ball"}).direction_deg.has_value()) << "gazed's default: towards the robot";
}

TEST(GazectlArgsTest, PokeTargetsActionsAndWatching) {
  const PokeArgs pixel = ParsePokeArgs({"--pixel", "160", "120", "--action", "pull-in", "--out", "d"});
  EXPECT_EQ(pixel.target.kind, LookArgs::Kind::kPixel);
  EXPECT_EQ(pixel.target.a, 160);
  EXPECT_EQ(pixel.action, "pull-in");
  EXPECT_EQ(pixel.out, "d");
  const PokeArgs watch = ParsePokeArgs({"--object", "target-2", "--action", "watch", "--watch-for", "20"});
  EXPECT_EQ(watch.target.object, "target-2");
  EXPECT_EQ(watch.action, "watch");
  EXPECT_EQ(watch.watch_for_s, 20);
  EXPECT_EQ(ParsePokeArgs({"--cancel", "pokes/3"}).cancel, "pokes/3");
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {}, {"--action", "watch"}, {"--object", "t", "--action", "kick"}, {"--object", "t", "--watch-for", "5"},
           {"--object", "t", "--action", "watch", "--watch-for", "0"}, {"--azimuth", "3"}, {"--pixel", "1"},
           {"--cancel", "pokes/1", "--object", "t"}}) {
    EXPECT_THROW(ParsePokeArgs(bad), UsageError) << ::testing::PrintToString(bad);
  }
}

TEST(GazectlArgsTest, ObjectByIdOrNumberShownOrForgotten) {
  const ObjectArgs shown = ParseObjectArgs({"objects/2", "--out", "d"});
  EXPECT_EQ(shown.id, "objects/2");
  EXPECT_EQ(shown.out, "d");
  EXPECT_FALSE(shown.forget);
  EXPECT_EQ(ParseObjectArgs({"3"}).id, "objects/3") << "a bare number";
  EXPECT_TRUE(ParseObjectArgs({"objects/3", "--forget"}).forget);
  for (const std::vector<std::string>& bad : std::vector<std::vector<std::string>>{
           {}, {"--out", "d"}, {"objects/1", "--out"}, {"objects/1", "--forget", "--out", "d"}, {"objects/1", "--kick"}}) {
    EXPECT_THROW(ParseObjectArgs(bad), UsageError) << ::testing::PrintToString(bad);
  }
}

}  // namespace
}  // namespace gazectl
