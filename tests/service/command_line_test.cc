#include "service/app/command_line.h"

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>

namespace gazed {
namespace {

std::string ErrorOf(const std::vector<std::string>& args) {
  try {
    ParseGazedCommandLine(args);
  } catch (const ConfigError& error) {
    return error.what();
  }
  return "(no error)";
}

std::string WriteConfig(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/gazed-" + std::to_string(getpid()) + ".conf";
  std::ofstream(path) << text;
  return path;
}

TEST(CommandLineTest, NoArgumentsRunsOnDefaults) {
  const GazedCommand command = ParseGazedCommandLine({});
  EXPECT_EQ(command.action, GazedCommand::Action::kRun);
  EXPECT_EQ(FormatConfig(command.config), FormatConfig(Config{}));
}

TEST(CommandLineTest, FlagsOverrideTheFileWhereverTheyAppear) {
  const std::string path =
      WriteConfig("grpc.address = 127.0.0.1:6000\ndds.domain = 3\ncamera.rate_hz = 10\n");
  const GazedCommand command = ParseGazedCommandLine(
      {"--dds-domain", "9", "--config", path, "--grpc-address", "127.0.0.1:7000",
       "--set", "camera.width=640"});
  EXPECT_EQ(command.config.grpc_address, "127.0.0.1:7000");
  EXPECT_EQ(command.config.dds.domain, 9);
  EXPECT_DOUBLE_EQ(command.config.camera.rate_hz, 10);
  EXPECT_EQ(command.config.camera.width, 640);
}

TEST(CommandLineTest, HelpListsEveryKey) {
  EXPECT_EQ(ParseGazedCommandLine({"--help"}).action, GazedCommand::Action::kHelp);
  const std::string usage = GazedUsage();
  for (const auto& doc : ConfigKeyDocs()) EXPECT_NE(usage.find(doc.key), std::string::npos);
}

TEST(CommandLineTest, Errors) {
  EXPECT_EQ(ErrorOf({"--port", "1"}), "unknown argument '--port' (see gazed --help)");
  EXPECT_EQ(ErrorOf({"--dds-domain"}), "--dds-domain needs a value (see gazed --help)");
  EXPECT_EQ(ErrorOf({"--dds-domain", "999"}),
            "command line: dds.domain: '999' is not an integer in [0, 232]");
  EXPECT_EQ(ErrorOf({"--set", "camera.width"}), "--set needs KEY=VALUE, got 'camera.width'");
  EXPECT_EQ(ErrorOf({"--set", "camera.colour=red"}),
            "command line: unknown key 'camera.colour' (gazed --help lists the keys)");
  const std::string path = WriteConfig("dds.domain = 3\nbogus = 1\n");
  EXPECT_EQ(ErrorOf({"--config", path}),
            path + ":2: unknown key 'bogus' (gazed --help lists the keys)");
}

}  // namespace
}  // namespace gazed
