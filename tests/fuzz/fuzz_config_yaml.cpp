// Fuzz target: the YAML config loader (components/common ConfigNode). Any text parses to a
// ConfigNode or fails with a ConfigError; every accessor on every node of the tree either
// returns a value or throws a ConfigError. Anything else (another exception, a crash, a
// sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "vtol/common/config.hpp"

namespace {

template <typename F>
void expect_config_error_or_value(F&& f) {
  try {
    f();
  } catch (const vtol::ConfigError&) {
  }
}

void walk(const vtol::ConfigNode& n, int depth) {
  if (depth > 64) return;
  (void)n.line();
  expect_config_error_or_value([&] { (void)n.as_double(); });
  expect_config_error_or_value([&] { (void)n.as_int(); });
  expect_config_error_or_value([&] { (void)n.as_bool(); });
  expect_config_error_or_value([&] { (void)n.as_string(); });
  expect_config_error_or_value([&] { (void)n.as_doubles(); });
  expect_config_error_or_value([&] { (void)n.as_vector3(); });
  expect_config_error_or_value([&] { (void)n.at(0); });
  expect_config_error_or_value([&] { n.fail("x", "reason"); });
  if (n.is_sequence()) {
    for (std::size_t i = 0; i < n.size() && i < 64; ++i) walk(n.at(i), depth + 1);
  }
  if (n.is_map()) {
    std::vector<std::string> keys;
    expect_config_error_or_value([&] { keys = n.keys(); });
    for (std::size_t i = 0; i < keys.size() && i < 64; ++i) {
      const std::string& k = keys[i];
      (void)n.has(k);
      expect_config_error_or_value([&] { (void)n.get_double_in(k, -1.0, 1.0); });
      expect_config_error_or_value([&] { (void)n.get_positive(k); });
      expect_config_error_or_value([&] { (void)n.get_int_in(k, -10, 10); });
      expect_config_error_or_value([&] { (void)n.get_string_or(k, ""); });
      expect_config_error_or_value([&] { (void)n.get_bool_or(k, false); });
      expect_config_error_or_value([&] { walk(n[k], depth + 1); });
    }
    expect_config_error_or_value([&] { (void)n["no such key"]; });
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    walk(vtol::ConfigNode::parse(text, "fuzz.yaml"), 0);
  } catch (const vtol::ConfigError&) {
  }
  return 0;
}
