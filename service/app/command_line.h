#pragma once

#include <string>
#include <vector>

#include "service/app/config.h"

namespace gazed {

/// What `gazed` was asked to do by its command line.
struct GazedCommand {
  enum class Action { kRun, kHelp, kVersion, kPrintConfig };
  Action action = Action::kRun;
  Config config;  // defaults, then --config FILE, then flags in order
};

/// Parses `gazed [--config FILE] [--grpc-address HOST:PORT] [--dds-domain N]
/// [--set KEY=VALUE]... [--print-config] [--help] [--version]`. Flags override the file
/// wherever they appear. @throws ConfigError naming the bad flag or value.
GazedCommand ParseGazedCommandLine(const std::vector<std::string>& args);

/// The text of `gazed --help`: usage, flags, and every config key with its default.
std::string GazedUsage();

}  // namespace gazed
