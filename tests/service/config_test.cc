#include "service/app/config.h"

#include <algorithm>
#include <cctype>
#include <fstream>

#include <gtest/gtest.h>

namespace gazed {
namespace {

std::string ErrorOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(ConfigTest, EveryKeyIsDocumentedWithItsDefault) {
  const auto docs = ConfigKeyDocs();
  ASSERT_EQ(docs.size(), 25u);
  EXPECT_TRUE(std::any_of(docs.begin(), docs.end(), [](const auto& d) { return d.key == "pokes.path"; }));
  EXPECT_TRUE(std::any_of(docs.begin(), docs.end(), [](const auto& d) { return d.key == "headpose.tracker"; }));
  EXPECT_EQ(docs[0].key, "grpc.address");
  EXPECT_EQ(docs[0].default_value, "127.0.0.1:50051");
  for (const auto& doc : docs) EXPECT_FALSE(doc.help.empty()) << doc.key;
}

TEST(ConfigTest, FormatThenParseRoundTrips) {
  Config config;
  SetConfigValue(&config, "dds.peers", "10.0.0.2, 10.0.0.3");
  SetConfigValue(&config, "camera.rate_hz", "12.5");
  SetConfigValue(&config, "log.level", "debug");
  Config parsed;
  ApplyConfigText(&parsed, FormatConfig(config), "printed");
  EXPECT_EQ(FormatConfig(parsed), FormatConfig(config));
  EXPECT_EQ(parsed.dds.peers, (std::vector<std::string>{"10.0.0.2", "10.0.0.3"}));
  EXPECT_DOUBLE_EQ(parsed.camera.rate_hz, 12.5);
  EXPECT_EQ(parsed.log_level, LogLevel::kDebug);
}

TEST(ConfigTest, TextWithCommentsAndBlankLines) {
  Config config;
  ApplyConfigText(&config,
                  "# gazed\n\n  grpc.address = 127.0.0.1:6000   # trailing\r\n"
                  "dds.domain=7\ncamera.loop = false\n",
                  "a.conf");
  EXPECT_EQ(config.grpc_address, "127.0.0.1:6000");
  EXPECT_EQ(config.dds.domain, 7);
  EXPECT_FALSE(config.camera.loop);
}

TEST(ConfigTest, UnknownKeyNamesFileAndLine) {
  Config config;
  EXPECT_EQ(ErrorOf([&] { ApplyConfigText(&config, "\ncamera.fps = 30\n", "gazed.conf"); }),
            "gazed.conf:2: unknown key 'camera.fps' (gazed --help lists the keys)");
}

TEST(ConfigTest, LineWithoutEquals) {
  Config config;
  EXPECT_EQ(ErrorOf([&] { ApplyConfigText(&config, "dds.domain 3", "x.conf"); }),
            "x.conf:1: expected 'key = value', got 'dds.domain 3'");
}

struct BadValueCase {
  const char* key;
  const char* value;
  const char* message;
};

class BadValueTest : public ::testing::TestWithParam<BadValueCase> {};

TEST_P(BadValueTest, IsRejectedWithTheRange) {
  Config config;
  const std::string before = FormatConfig(config);
  EXPECT_EQ(ErrorOf([&] { SetConfigValue(&config, GetParam().key, GetParam().value); }),
            GetParam().message);
  EXPECT_EQ(FormatConfig(config), before) << "a rejected value must change nothing";
}

INSTANTIATE_TEST_SUITE_P(
    Keys, BadValueTest,
    ::testing::Values(
        BadValueCase{"dds.domain", "233", "dds.domain: '233' is not an integer in [0, 232]"},
        BadValueCase{"dds.domain", "-1", "dds.domain: '-1' is not an integer in [0, 232]"},
        BadValueCase{"dds.domain", "7x", "dds.domain: '7x' is not an integer in [0, 232]"},
        BadValueCase{"camera.rate_hz", "nan", "camera.rate_hz: 'nan' is not a rate in Hz in (0, 1000]"},
        BadValueCase{"camera.rate_hz", "0", "camera.rate_hz: '0' is not a rate in Hz in (0, 1000]"},
        BadValueCase{"camera.rate_hz", "inf", "camera.rate_hz: 'inf' is not a rate in Hz in (0, 1000]"},
        BadValueCase{"camera.width", "8", "camera.width: '8' is not an integer in [16, 4096]"},
        BadValueCase{"camera.source", "v4l2", "camera.source: 'v4l2' is not sim, remote, test_scene or video"},
        BadValueCase{"camera.loop", "yes", "camera.loop: 'yes' is not true or false"},
        BadValueCase{"camera.name", "Left Eye", "camera.name: 'Left Eye' is not a name of lower-case letters, digits and _"},
        BadValueCase{"grpc.address", "localhost", "grpc.address: 'localhost' is not a HOST:PORT address with a port in [1, 65535], e.g. 127.0.0.1:50051"},
        BadValueCase{"grpc.address", "127.0.0.1:70000", "grpc.address: '127.0.0.1:70000' is not a HOST:PORT address with a port in [1, 65535], e.g. 127.0.0.1:50051"},
        BadValueCase{"dds.interface", "eth0", "dds.interface: 'eth0' is not an IPv4 address such as 192.168.1.20, or any"},
        BadValueCase{"dds.peers", "10.0.0.2,robot", "dds.peers: 'robot' is not an IPv4 address such as 192.168.1.20"},
        BadValueCase{"sim.mode", "slow", "sim.mode: 'slow' is not realtime, fast or paused"},
        BadValueCase{"sim.push_every_s", "-5", "sim.push_every_s: '-5' is not seconds (0 for never) in (0, 3600]"},
        BadValueCase{"camera.fov_deg", "180", "camera.fov_deg: '180' is not an angle in degrees in (0, 170]"},
        BadValueCase{"events.replay", "50", "events.replay: '50' is not an integer in [100, 1000000]"},
        BadValueCase{"log.level", "verbose", "log.level: 'verbose' is not debug, info, warn or error"}),
    [](const ::testing::TestParamInfo<BadValueCase>& param_info) {
      std::string name = std::string(param_info.param.key) + "_" + std::to_string(param_info.index);
      for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
      return name;
    });

TEST(ConfigTest, VideoSourceNeedsAPath) {
  Config config;
  SetConfigValue(&config, "camera.source", "video");
  EXPECT_EQ(ErrorOf([&] { ValidateConfig(config); }),
            "camera.source = video needs camera.video_path (a video file to play)");
}

TEST(ConfigTest, MissingFile) {
  Config config;
  EXPECT_EQ(ErrorOf([&] { ApplyConfigFile(&config, "/nonexistent/gazed.conf"); }),
            "cannot read config file '/nonexistent/gazed.conf'");
}

TEST(ConfigTest, ShippedExampleFileIsTheDefaults) {
  Config config;
  ApplyConfigFile(&config, GAZED_EXAMPLE_CONFIG);
  EXPECT_EQ(FormatConfig(config), FormatConfig(Config{}));
}

}  // namespace
}  // namespace gazed
