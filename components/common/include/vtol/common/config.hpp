// Typed access to YAML configuration with errors that name file, line and field.
//
// ConfigNode wraps a yaml-cpp node together with the file it came from and its dotted path
// (`rotors[2].position_body_m`), so every failed lookup or conversion becomes a ConfigError
// a user can act on. It does not know any schema: components read their own fields.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "vtol/common/errors.hpp"

namespace vtol {

class ConfigNode {
 public:
  // Loads a YAML file; a missing or unparsable file is a ConfigError.
  static ConfigNode load_file(const std::string& path);
  // Parses YAML text (tests, inline overrides); `origin` names it in errors.
  static ConfigNode parse(const std::string& text, const std::string& origin = "<inline>");

  ConfigNode(YAML::Node node, std::string file, std::string path);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const;  // 1-based line of this node in its file, 0 when unknown

  bool has(const std::string& key) const;
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  std::size_t size() const { return node_.size(); }

  // Child of a map; missing key is a ConfigError.
  ConfigNode operator[](const std::string& key) const;
  // Element of a sequence; out of range is a ConfigError.
  ConfigNode at(std::size_t index) const;
  // Keys of a map, in file order.
  std::vector<std::string> keys() const;

  // Scalar conversions; wrong type is a ConfigError naming the expected type.
  double as_double() const;
  long as_int() const;
  bool as_bool() const;
  std::string as_string() const;
  std::vector<double> as_doubles() const;
  Eigen::Vector3d as_vector3() const;

  // Field access with checks. `get_*` require the key; `value_or` variants default.
  double get_double(const std::string& key) const { return (*this)[key].as_double(); }
  long get_int(const std::string& key) const { return (*this)[key].as_int(); }
  bool get_bool(const std::string& key) const { return (*this)[key].as_bool(); }
  std::string get_string(const std::string& key) const { return (*this)[key].as_string(); }
  Eigen::Vector3d get_vector3(const std::string& key) const { return (*this)[key].as_vector3(); }
  double get_double_or(const std::string& key, double fallback) const;
  long get_int_or(const std::string& key, long fallback) const;
  bool get_bool_or(const std::string& key, bool fallback) const;
  std::string get_string_or(const std::string& key, const std::string& fallback) const;

  // Range-checked reads: `lo <= value <= hi`, else a ConfigError with the range.
  double get_double_in(const std::string& key, double lo, double hi) const;
  double get_positive(const std::string& key) const;  // > 0 and finite
  long get_int_in(const std::string& key, long lo, long hi) const;

  // Schema check: this node is a map whose keys are all in `allowed`; anything else (a
  // misspelt optional key would otherwise be ignored without a word) is a ConfigError at
  // that key's line, naming the allowed keys.
  void allow_only(const std::vector<std::string>& allowed) const;

  // A ConfigError located at this node (or its child `key`).
  [[noreturn]] void fail(const std::string& reason) const;
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

  const YAML::Node& yaml() const { return node_; }

 private:
  std::string child_path(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

// A number as YAML that reads back as the same double, bit for bit (%.17g): for state
// written by a process and read by its successor.
std::string yaml_exact(double value);

}  // namespace vtol
