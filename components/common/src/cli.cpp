#include "vtol/common/cli.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>

namespace vtol {

CommandLine::CommandLine(int argc, char** argv, std::set<std::string> value_flags, std::set<std::string> bool_flags)
    : program_(argc > 0 ? argv[0] : "") {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0 || arg == "--") {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::string value;
    bool has_inline_value = false;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_inline_value = true;
    }
    if (bool_flags.count(name)) {
      if (has_inline_value) throw UsageError("flag --" + name + " takes no value");
      bools_.insert(name);
    } else if (value_flags.count(name)) {
      if (!has_inline_value) {
        if (i + 1 >= argc) throw UsageError("flag --" + name + " needs a value");
        value = argv[++i];
      }
      values_[name] = value;
    } else {
      throw UsageError("unknown flag --" + name);
    }
  }
}

std::string CommandLine::get(const std::string& flag, const std::string& fallback) const {
  const auto it = values_.find(flag);
  return it == values_.end() ? fallback : it->second;
}

std::string CommandLine::require(const std::string& flag) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) throw UsageError("missing required flag --" + flag);
  return it->second;
}

double CommandLine::get_double(const std::string& flag, double fallback) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0') throw UsageError("flag --" + flag + " needs a number, got '" + it->second + "'");
  return v;
}

long CommandLine::get_int(const std::string& flag, long fallback) const {
  const auto it = values_.find(flag);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  const long v = std::strtol(it->second.c_str(), &end, 10);
  if (end == it->second.c_str() || *end != '\0') throw UsageError("flag --" + flag + " needs an integer, got '" + it->second + "'");
  return v;
}

int run_main(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: usage: %s\n", program.c_str(), e.what());
    return kExitBadInput;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s: config error: %s\n", program.c_str(), e.what());
    return kExitBadInput;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s: input error: %s\n", program.c_str(), e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program.c_str(), e.what());
    return kExitFailure;
  }
}

}  // namespace vtol
