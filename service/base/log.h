#pragma once

#include <sstream>
#include <string>
#include <string_view>

namespace gazed {

/// Severity of a log line; lines below the global level are dropped.
enum class LogLevel { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3 };

/// Parses "debug", "info", "warn" or "error"; returns false for anything else.
bool ParseLogLevel(std::string_view text, LogLevel* level);
std::string_view LogLevelName(LogLevel level);

/// Sets the lowest level written. Thread-safe.
void SetLogLevel(LogLevel level);
bool LogEnabled(LogLevel level);

/// One log line, written to stderr as "2026-12-13T22:10:01.123Z INFO  text" when it goes
/// out of scope. Lines from different threads never interleave.
class LogLine {
 public:
  explicit LogLine(LogLevel level) : level_(level) {}
  ~LogLine();
  LogLine(const LogLine&) = delete;
  LogLine& operator=(const LogLine&) = delete;

  template <typename T>
  LogLine& operator<<(const T& value) {
    text_ << value;
    return *this;
  }

 private:
  LogLevel level_;
  std::ostringstream text_;
};

}  // namespace gazed

#define GAZED_LOG(severity)                                    \
  if (!::gazed::LogEnabled(::gazed::LogLevel::k##severity)) {  \
  } else                                                       \
    ::gazed::LogLine(::gazed::LogLevel::k##severity)
