#include "vtol/common/config.hpp"

#include <cstdio>

#include <algorithm>

#include <fstream>
#include <sstream>

namespace vtol {

ConfigNode ConfigNode::load_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, 0, "", "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

ConfigNode ConfigNode::parse(const std::string& text, const std::string& origin) {
  try {
    return ConfigNode(YAML::Load(text), origin, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(origin, e.mark.is_null() ? 0 : e.mark.line + 1, "", "YAML syntax: " + e.msg);
  }
}

ConfigNode::ConfigNode(YAML::Node node, std::string file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

int ConfigNode::line() const {
  const YAML::Mark mark = node_.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

std::string ConfigNode::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool ConfigNode::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

ConfigNode ConfigNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) fail("expected a map with key '" + key + "'");
  const YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) throw ConfigError(file_, line(), child_path(key), "missing");
  return ConfigNode(child, file_, child_path(key));
}

ConfigNode ConfigNode::at(std::size_t index) const {
  if (!node_.IsSequence()) fail("expected a list");
  if (index >= node_.size()) fail("has no element " + std::to_string(index));
  return ConfigNode(node_[index], file_, path_ + "[" + std::to_string(index) + "]");
}

std::vector<std::string> ConfigNode::keys() const {
  if (!node_.IsMap()) fail("expected a map");
  std::vector<std::string> out;
  for (const auto& kv : node_) {
    // YAML allows a list or a map as a key (`? [a, b]`); no schema of ours has one, and
    // converting it would escape as a yaml-cpp exception naming neither file nor field.
    if (!kv.first.IsScalar()) {
      const YAML::Mark mark = kv.first.Mark();
      throw ConfigError(file_, mark.is_null() ? line() : mark.line + 1, path_, "a key must be a plain name, not a list or a map");
    }
    out.push_back(kv.first.Scalar());
  }
  return out;
}

namespace {
template <typename T>
T convert(const ConfigNode& n, const char* type_name) {
  if (!n.yaml().IsScalar()) n.fail(std::string("expected ") + type_name);
  try {
    return n.yaml().as<T>();
  } catch (const YAML::Exception&) {
    n.fail(std::string("expected ") + type_name + ", got '" + n.yaml().Scalar() + "'");
  }
}
}  // namespace

double ConfigNode::as_double() const {
  const double v = convert<double>(*this, "a number");
  if (!std::isfinite(v)) fail("must be finite");
  return v;
}
long ConfigNode::as_int() const { return convert<long>(*this, "an integer"); }
bool ConfigNode::as_bool() const { return convert<bool>(*this, "true or false"); }
std::string ConfigNode::as_string() const { return convert<std::string>(*this, "a string"); }

std::vector<double> ConfigNode::as_doubles() const {
  if (!node_.IsSequence()) fail("expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i).as_double());
  return out;
}

Eigen::Vector3d ConfigNode::as_vector3() const {
  const std::vector<double> v = as_doubles();
  if (v.size() != 3) fail("expected 3 numbers, got " + std::to_string(v.size()));
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

double ConfigNode::get_double_or(const std::string& key, double fallback) const {
  return has(key) ? get_double(key) : fallback;
}
long ConfigNode::get_int_or(const std::string& key, long fallback) const {
  return has(key) ? get_int(key) : fallback;
}
bool ConfigNode::get_bool_or(const std::string& key, bool fallback) const {
  return has(key) ? get_bool(key) : fallback;
}
std::string ConfigNode::get_string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? get_string(key) : fallback;
}

double ConfigNode::get_double_in(const std::string& key, double lo, double hi) const {
  const ConfigNode n = (*this)[key];
  const double v = n.as_double();
  if (v < lo || v > hi) {
    std::ostringstream reason;
    reason << "value " << v << " outside [" << lo << ", " << hi << "]";
    n.fail(reason.str());
  }
  return v;
}

double ConfigNode::get_positive(const std::string& key) const {
  const ConfigNode n = (*this)[key];
  const double v = n.as_double();
  if (!(v > 0.0)) {
    std::ostringstream reason;
    reason << "must be > 0, got " << v;
    n.fail(reason.str());
  }
  return v;
}

long ConfigNode::get_int_in(const std::string& key, long lo, long hi) const {
  const ConfigNode n = (*this)[key];
  const long v = n.as_int();
  if (v < lo || v > hi) {
    n.fail("value " + std::to_string(v) + " outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

void ConfigNode::fail(const std::string& reason) const { throw ConfigError(file_, line(), path_, reason); }

void ConfigNode::allow_only(const std::vector<std::string>& allowed) const {
  if (!node_.IsMap()) fail("expected a map");
  for (const std::string& key : keys()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
    fail(key, "unknown key (allowed: " + list + ")");
  }
}

void ConfigNode::fail(const std::string& key, const std::string& reason) const {
  const int at_line = has(key) ? (*this)[key].line() : line();
  throw ConfigError(file_, at_line, child_path(key), reason);
}

std::string yaml_exact(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

}  // namespace vtol
