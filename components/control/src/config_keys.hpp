// Internal: strict key checking for the control component's YAML blocks (controller config
// and mission). A misspelt optional key would otherwise be ignored without a word.
#pragma once

#include <algorithm>
#include <initializer_list>
#include <string>

#include "vtol/common/config.hpp"

namespace vtol::control::detail {

inline void reject_unknown_keys(const ConfigNode& node, std::initializer_list<const char*> known) {
  for (const std::string& key : node.keys()) {
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return key == k; })) {
      node.fail(key, "unknown key");
    }
  }
}

}  // namespace vtol::control::detail
