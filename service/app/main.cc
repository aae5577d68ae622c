// gazed: the active-vision service. See `gazed --help`.
#include <cstdio>
#include <iostream>

#include "service/app/command_line.h"
#include "service/app/gazed_app.h"
#include "service/base/log.h"
#include "service/base/shutdown_signals.h"
#include "service/base/version.h"

int main(int argc, char** argv) {
  const sigset_t signals = gazed::BlockShutdownSignals();
  gazed::GazedCommand command;
  try {
    command = gazed::ParseGazedCommandLine(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const gazed::ConfigError& error) {
    std::fprintf(stderr, "gazed: %s\n", error.what());
    return 2;
  }
  switch (command.action) {
    case gazed::GazedCommand::Action::kHelp: std::cout << gazed::GazedUsage(); return 0;
    case gazed::GazedCommand::Action::kVersion: std::cout << "gazed " << gazed::kVersion << "\n"; return 0;
    case gazed::GazedCommand::Action::kPrintConfig: std::cout << gazed::FormatConfig(command.config); return 0;
    case gazed::GazedCommand::Action::kRun: break;
  }
  gazed::SetLogLevel(command.config.log_level);
  GAZED_LOG(Info) << "gazed " << gazed::kVersion << " starting";
  try {
    gazed::GazedApp app(command.config);
    GAZED_LOG(Info) << "gazed ready";
    GAZED_LOG(Info) << "received " << gazed::WaitForShutdownSignal(signals) << ", shutting down";
    app.Shutdown();
  } catch (const gazed::ConfigError& error) {
    std::fprintf(stderr, "gazed: %s\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "gazed: %s\n", error.what());
    return 1;
  }
  GAZED_LOG(Info) << "gazed stopped";
  return 0;
}
