#pragma once

#include <csignal>

namespace gazed {

/// Blocks SIGINT and SIGTERM in the calling thread and every thread it starts after (they
/// inherit the mask), so main alone takes them with WaitForShutdownSignal and shuts down
/// in order. Call first thing in main.
sigset_t BlockShutdownSignals();

/// Waits for SIGINT or SIGTERM; returns "SIGINT" or "SIGTERM".
const char* WaitForShutdownSignal(const sigset_t& signals);

}  // namespace gazed
