// Minimal flag parsing for the project's executables: `--name value`, `--name=value`,
// boolean `--flag`, and positional words. Unknown or malformed flags are UsageErrors, which
// `run_main` prints as one line with exit code 2.
#pragma once

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "vtol/common/errors.hpp"

namespace vtol {

class CommandLine {
 public:
  // `value_flags` take a value; `bool_flags` take none. Both without the leading "--".
  CommandLine(int argc, char** argv, std::set<std::string> value_flags, std::set<std::string> bool_flags = {});

  bool has(const std::string& flag) const { return values_.count(flag) || bools_.count(flag); }
  std::string get(const std::string& flag, const std::string& fallback = "") const;
  std::string require(const std::string& flag) const;
  double get_double(const std::string& flag, double fallback) const;
  long get_int(const std::string& flag, long fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }
  const std::string& program() const { return program_; }

 private:
  std::string program_;
  std::map<std::string, std::string> values_;
  std::set<std::string> bools_;
  std::vector<std::string> positional_;
};

// Runs `body`, mapping ConfigError/InputError/UsageError to one stderr line and exit 2,
// other exceptions to one line and exit 1. Every main is `return vtol::run_main(...)`.
int run_main(const std::string& program, const std::function<int()>& body);

}  // namespace vtol
