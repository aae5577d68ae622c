// Every bad input to gazed and gazectl gives one clear line and a non-zero exit.
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "service/base/version.h"
#include "tests/integration/gazed_fixture.h"

namespace gazed::testing {
namespace {

Completed Gazed(std::vector<std::string> args) {
  args.insert(args.begin(), GAZED_BINARY);
  return Run(args);
}

// The error line gazed ends with (log lines from start-up may come before it).
std::string LastLine(const std::string& text) {
  const auto end = text.size() > 0 && text.back() == '\n' ? text.size() - 1 : text.size();
  const auto start = text.rfind('\n', end == 0 ? 0 : end - 1);
  return text.substr(start == std::string::npos ? 0 : start + 1);
}

Completed Gazectl(std::vector<std::string> args) {
  args.insert(args.begin(), GAZECTL_BINARY);
  return Run(args);
}

TEST(GazedCommandLineTest, HelpAndVersion) {
  const Completed help = Gazed({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("usage: gazed [--config FILE] [--grpc-address HOST:PORT] [--dds-domain N]"),
            std::string::npos);
  EXPECT_NE(help.out.find("camera.rate_hz"), std::string::npos);
  const Completed version = Gazed({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out, std::string("gazed ") + kVersion + "\n");
}

struct BadStart {
  std::vector<std::string> args;
  std::string message;
};

TEST(GazedCommandLineTest, BadInputIsOneLineAndExitCode2) {
  const std::string conf = ::testing::TempDir() + "/gazed-bad-" + std::to_string(getpid()) + ".conf";
  std::ofstream(conf) << "# ok\ncamera.rate_hz = 30\ncamera.fps = 30\n";
  const std::vector<BadStart> cases = {
      {{"--bogus"}, "gazed: unknown argument '--bogus' (see gazed --help)\n"},
      {{"--dds-domain", "500"},
       "gazed: command line: dds.domain: '500' is not an integer in [0, 232]\n"},
      {{"--grpc-address", "nohost"},
       "gazed: command line: grpc.address: 'nohost' is not a HOST:PORT address with a port in "
       "[1, 65535], e.g. 127.0.0.1:50051\n"},
      {{"--set", "camera.rate_hz=nan"},
       "gazed: command line: camera.rate_hz: 'nan' is not a rate in Hz in (0, 1000]\n"},
      {{"--config", "/nonexistent.conf"}, "gazed: cannot read config file '/nonexistent.conf'\n"},
      {{"--config", conf},
       "gazed: " + conf + ":3: unknown key 'camera.fps' (gazed --help lists the keys)\n"},
      {{"--set", "camera.source=video"},
       "gazed: camera.source = video needs camera.video_path (a video file to play)\n"},
      {{"--set", "camera.source=video", "--set", "camera.video_path=/nonexistent.avi",
        "--grpc-address", "127.0.0.1:" + std::to_string(FreePort())},
       "gazed: camera.video_path: cannot open video '/nonexistent.avi' (missing, unreadable, "
       "or not a format OpenCV can decode)\n"},
  };
  for (const auto& bad : cases) {
    const Completed result = Gazed(bad.args);
    EXPECT_EQ(result.exit_code, 2) << bad.args[0];
    EXPECT_EQ(LastLine(result.err), bad.message) << result.err;
  }
}

TEST(GazedCommandLineTest, BusyPortIsAClearErrorNotASharedPort) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof(address);
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
  ASSERT_EQ(listen(fd, 1), 0);
  ASSERT_EQ(getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length), 0);
  const std::string busy = "127.0.0.1:" + std::to_string(ntohs(address.sin_port));
  const Completed result =
      Gazed({"--grpc-address", busy, "--dds-domain", std::to_string(PrivateDomain())});
  close(fd);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("gazed: cannot listen on " + busy +
                            ": the port is in use or the address is not on this host "
                            "(choose another with --grpc-address HOST:PORT)\n"),
            std::string::npos)
      << result.err;
  // Nothing but that line and gazed's own log lines: no dump from gRPC core.
  EXPECT_EQ(std::regex_replace(result.err, std::regex(R"(\d{4}-\d\d-\d\dT[^\n]*\n)"), ""),
            "gazed: cannot listen on " + busy + ": the port is in use or the address is not on this host "
            "(choose another with --grpc-address HOST:PORT)\n");
}

TEST(GazectlTest, UnreachableServiceFailsWithinTheTimeout) {
  const std::string nowhere = "127.0.0.1:" + std::to_string(FreePort());
  const Completed status = Gazectl({"--address", nowhere, "--timeout", "1", "status"});
  EXPECT_EQ(status.exit_code, 1);
  EXPECT_NE(status.err.find("gazectl: cannot reach gazed at " + nowhere + " within 1 s"),
            std::string::npos)
      << status.err;
  const Completed watch = Gazectl({"--domain", std::to_string(PrivateDomain()), "--timeout", "1",
                                   "watch", "frames", "--count", "3"});
  EXPECT_EQ(watch.exit_code, 1);
  EXPECT_NE(watch.err.find("gazectl: no frame on rt/gazed/left_eye/image_raw in DDS domain " +
                           std::to_string(PrivateDomain()) + " for 1 s"),
            std::string::npos)
      << watch.err;
}

TEST(GazectlTest, BadCommandLinesExit2) {
  EXPECT_EQ(Gazectl({}).err, "gazectl: no verb given (see gazectl --help)\n");
  EXPECT_EQ(Gazectl({"fly"}).err, "gazectl: unknown verb 'fly' (see gazectl --help)\n");
  EXPECT_EQ(Gazectl({"--timeout", "-3", "status"}).err,
            "gazectl: --timeout: '-3' is not a number in [0.001, 3600] (see gazectl --help)\n");
  const Completed bad_watch = Gazectl({"watch", "pixels"});
  EXPECT_EQ(bad_watch.exit_code, 2);
  EXPECT_EQ(bad_watch.err,
            "gazectl: watch needs a stream: 'watch frames [--count N] [--camera NAME]' or 'watch gaze "
            "[--count N]' (see gazectl --help)\n");
}

TEST(GazectlTest, StatusAndWatchAgainstARunningService) {
  GazedProcess gazed;
  ASSERT_TRUE(gazed.serving()) << gazed.process().Stderr();
  const Completed status = Gazectl({"--address", gazed.address(), "status"});
  EXPECT_EQ(status.exit_code, 0) << status.err;
  EXPECT_NE(status.out.find(std::string("gazed ") + kVersion + " at " + gazed.address()),
            std::string::npos) << status.out;
  EXPECT_NE(status.out.find("camera     RUNNING"), std::string::npos) << status.out;
  const Completed health = Gazectl({"--address", gazed.address(), "health"});
  EXPECT_EQ(health.exit_code, 0);
  EXPECT_EQ(health.out, "SERVING\n");
  const Completed watch = Gazectl({"--domain", std::to_string(gazed.domain()), "--timeout", "10",
                                   "watch", "frames", "--count", "20", "--camera", "camera"});
  EXPECT_EQ(watch.exit_code, 0) << watch.err;
  EXPECT_NE(watch.out.find("first frame: 320x240 rgb8, frame camera_optical_frame"),
            std::string::npos) << watch.out;
  EXPECT_NE(watch.out.find("total: 20 frames"), std::string::npos) << watch.out;
  EXPECT_NE(watch.out.find("dropped 0,"), std::string::npos) << watch.out;
}

}  // namespace
}  // namespace gazed::testing
