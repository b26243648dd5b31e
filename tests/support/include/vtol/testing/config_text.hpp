// Test support for the "a bad file names its field" tests: a known-good config text with one
// piece replaced, and the message of the ConfigError a parse of it throws.
#pragma once

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "vtol/common/errors.hpp"

namespace vtol::testing {

// `text` with its first `from` replaced by `to`; a test failure when `from` is not there
// (the edit would test nothing).
inline std::string with_replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// What the ConfigError thrown by `parse` says, "" when it throws none.
inline std::string config_error_of(const std::function<void()>& parse) {
  try {
    parse();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace vtol::testing
