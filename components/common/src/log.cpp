#include "vtol/common/log.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace vtol {

namespace {
const auto g_start = std::chrono::steady_clock::now();

LogLevel level_from_environment() {
  const char* env = std::getenv("VTOL_LOG_LEVEL");
  if (!env) return LogLevel::kInfo;
  if (!std::strcmp(env, "debug")) return LogLevel::kDebug;
  if (!std::strcmp(env, "warn")) return LogLevel::kWarn;
  if (!std::strcmp(env, "error")) return LogLevel::kError;
  return LogLevel::kInfo;
}

const char* name_of(LogLevel level) {
  switch (level) {
    case LogLevel::kDebug: return "debug";
    case LogLevel::kInfo: return "info";
    case LogLevel::kWarn: return "warn";
    case LogLevel::kError: return "error";
  }
  return "?";
}
}  // namespace

Log::Log(std::string component) : component_(std::move(component)) {}

bool Log::enabled(LogLevel level) const {
  static const LogLevel threshold = level_from_environment();
  return level >= threshold;
}

void Log::write(LogLevel level, const std::string& text) const {
  if (!enabled(level)) return;
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - g_start).count();
  // One fprintf per line keeps lines from different threads whole.
  std::fprintf(stderr, "[%11.6f %s] %s: %s\n", t, component_.c_str(), name_of(level), text.c_str());
}

}  // namespace vtol
