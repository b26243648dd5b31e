// JSON text of single values, for the flat summary.json the scenario code writes.
#pragma once

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace vtol::scenario::json {

inline std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

inline std::string number(const std::optional<double>& v) { return v ? number(*v) : "null"; }

inline std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

inline const char* boolean(bool b) { return b ? "true" : "false"; }

}  // namespace vtol::scenario::json
