#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace gazed::testing {

/// A child process started as a user would start it, with stdout and stderr captured in
/// files. Killed (SIGKILL) and reaped on destruction if still running.
class Subprocess {
 public:
  /// Starts `argv[0]` (a path) with the rest as arguments. Aborts the test on failure.
  explicit Subprocess(std::vector<std::string> argv);
  ~Subprocess();
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;

  /// Waits up to `timeout` for the process to exit; its exit code (128 + signal number if
  /// it was killed by a signal), or std::nullopt if it is still running.
  std::optional<int> Wait(std::chrono::milliseconds timeout);

  /// Sends `signal_number` (e.g. SIGTERM).
  void Signal(int signal_number);

  /// Waits up to `timeout` until stdout holds `text` followed by the end of its line; the
  /// rest of that line after `text`, or std::nullopt if the process exited or the time ran
  /// out first.
  std::optional<std::string> WaitForLine(const std::string& text, std::chrono::milliseconds timeout);

  /// Everything written so far.
  std::string Stdout() const;
  std::string Stderr() const;

  pid_t pid() const { return pid_; }

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
  std::string stdout_path_, stderr_path_;
};

/// Runs a command to completion (at most `timeout`, then it is killed) and returns it.
struct Completed {
  int exit_code = -1;
  std::string out, err;
};
Completed Run(std::vector<std::string> argv,
              std::chrono::milliseconds timeout = std::chrono::seconds(30));

/// A TCP port on 127.0.0.1 that was free a moment ago.
int FreePort();

/// A DDS domain id for this test process, away from the default domain 0.
int PrivateDomain();

}  // namespace gazed::testing
