// Error types of the whole stack. Configuration and input errors carry file, field and
// reason; `main` catches them once, prints one line and exits 2 (see exit_codes below).
#pragma once

#include <stdexcept>
#include <string>

namespace vtol {

// Exit codes shared by every executable.
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;      // runtime failure (DDS, solver, I/O)
constexpr int kExitBadInput = 2;     // bad configuration, flag or input file

// A configuration file or field is missing, malformed or out of range.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, int line, const std::string& field, const std::string& reason)
      : std::runtime_error(format(file, line, field, reason)), file_(file), line_(line), field_(field), reason_(reason) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }          // 1-based; 0 when unknown
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& field, const std::string& reason) {
    std::string where = file;
    if (line > 0) where += ":" + std::to_string(line);
    if (!field.empty()) where += ": field '" + field + "'";
    return where + ": " + reason;
  }
  std::string file_;
  int line_;
  std::string field_;
  std::string reason_;
};

// Bad data in an input file (CSV, log): names the file and line.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, long line, const std::string& reason)
      : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + reason) {}
};

// A bad command-line flag.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vtol
