#include "service/app/command_line.h"

#include <iomanip>
#include <sstream>
#include <utility>

namespace gazed {

GazedCommand ParseGazedCommandLine(const std::vector<std::string>& args) {
  GazedCommand command;
  std::string config_path;
  std::vector<std::pair<std::string, std::string>> overrides;  // applied after the file
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& flag = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw ConfigError(flag + " needs a value (see gazed --help)");
      return args[++i];
    };
    if (flag == "--help" || flag == "-h") {
      command.action = GazedCommand::Action::kHelp;
      return command;
    } else if (flag == "--version") {
      command.action = GazedCommand::Action::kVersion;
      return command;
    } else if (flag == "--print-config") {
      command.action = GazedCommand::Action::kPrintConfig;
    } else if (flag == "--config") {
      config_path = value();
    } else if (flag == "--grpc-address") {
      overrides.emplace_back("grpc.address", value());
    } else if (flag == "--dds-domain") {
      overrides.emplace_back("dds.domain", value());
    } else if (flag == "--set") {
      const std::string& assignment = value();
      const auto equals = assignment.find('=');
      if (equals == std::string::npos) {
        throw ConfigError("--set needs KEY=VALUE, got '" + assignment + "'");
      }
      overrides.emplace_back(assignment.substr(0, equals), assignment.substr(equals + 1));
    } else {
      throw ConfigError("unknown argument '" + flag + "' (see gazed --help)");
    }
  }
  if (!config_path.empty()) ApplyConfigFile(&command.config, config_path);
  for (const auto& [key, text] : overrides) {
    try {
      SetConfigValue(&command.config, key, text);
    } catch (const ConfigError& error) {
      throw ConfigError(std::string("command line: ") + error.what());
    }
  }
  ValidateConfig(command.config);
  return command;
}

std::string GazedUsage() {
  std::ostringstream out;
  out << "usage: gazed [--config FILE] [--grpc-address HOST:PORT] [--dds-domain N]\n"
         "             [--set KEY=VALUE]... [--print-config] [--help] [--version]\n"
         "\n"
         "gazed, the active-vision service: owns the camera, head and arms, serves the\n"
         "gaze.v1 gRPC API and streams frames and status over DDS. Runs until SIGINT/SIGTERM.\n"
         "\n"
         "  --config FILE            read 'key = value' lines ('#' starts a comment)\n"
         "  --grpc-address HOST:PORT same as --set grpc.address=HOST:PORT\n"
         "  --dds-domain N           same as --set dds.domain=N\n"
         "  --set KEY=VALUE          set any key below; flags override the file\n"
         "  --print-config           print the resulting configuration and exit\n"
         "\n"
         "keys (default):\n";
  for (const auto& doc : ConfigKeyDocs()) {
    out << "  " << std::left << std::setw(22) << doc.key << doc.help << " ("
        << (doc.default_value.empty() ? "empty" : doc.default_value) << ")\n";
  }
  return out.str();
}

}  // namespace gazed
