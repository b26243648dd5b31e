// Component-tagged logging to stderr: `[ 12.345678 allocator] warn: text`. The time is
// seconds since the process started (monotonic). Level from $VTOL_LOG_LEVEL
// (debug, info, warn, error; default info). Not for the control loop's hot path.
#pragma once

#include <sstream>
#include <string>

namespace vtol {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3 };

class Log {
 public:
  explicit Log(std::string component);
  void debug(const std::string& text) const { write(LogLevel::kDebug, text); }
  void info(const std::string& text) const { write(LogLevel::kInfo, text); }
  void warn(const std::string& text) const { write(LogLevel::kWarn, text); }
  void error(const std::string& text) const { write(LogLevel::kError, text); }
  void write(LogLevel level, const std::string& text) const;
  bool enabled(LogLevel level) const;
  const std::string& component() const { return component_; }

 private:
  std::string component_;
};

}  // namespace vtol
