// cv: block parsing and applying a grid point to a copy of the configuration document.
#include "vtol/alfa/search_space.hpp"

#include <algorithm>
#include <cctype>
#include <regex>

namespace vtol::alfa {

namespace {

std::vector<std::string> split_key(const ConfigNode& where, const std::string& key) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= key.size()) {
    const std::size_t dot = std::min(key.find('.', start), key.size());
    parts.push_back(key.substr(start, dot - start));
    if (parts.back().empty()) where.fail("key", "empty component in '" + key + "'");
    start = dot + 1;
  }
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

// The pair's node in detector.pairs, or an invalid node.
YAML::Node pair_node(const YAML::Node& root, const std::string& name) {
  const YAML::Node pairs = root["detector"]["pairs"];
  if (pairs && pairs.IsSequence()) {
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      if (pairs[i]["name"] && pairs[i]["name"].as<std::string>("") == name) return pairs[i];
    }
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

std::string flow_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

}  // namespace

SearchSpace load_search_space(const ConfigNode& root) {
  const ConfigNode cv = root["cv"];
  cv.allow_only({"folds", "parameters"});
  SearchSpace space;
  const std::string folds = cv.get_string_or("folds", "flight");
  if (folds == "flight") {
    space.folds = FoldKind::flight;
  } else if (folds == "day") {
    space.folds = FoldKind::day;
  } else {
    cv["folds"].fail("expected flight or day, got '" + folds + "'");
  }
  const ConfigNode params = cv["parameters"];
  if (!params.is_sequence() || params.size() == 0) params.fail("expected a non-empty list of {pair, key, values}");
  for (std::size_t i = 0; i < params.size(); ++i) {
    const ConfigNode p = params.at(i);
    p.allow_only({"pair", "key", "values"});
    SearchParameter s{p.get_string("pair"), p.get_string("key"), {}, {}, p};
    if (!pair_node(root.yaml(), s.pair).IsDefined()) p.fail("pair", "no pair '" + s.pair + "' in detector.pairs");
    split_key(p, s.key);
    const ConfigNode values = p["values"];
    if (!values.is_sequence() || values.size() == 0) values.fail("expected a non-empty list of values");
    for (std::size_t v = 0; v < values.size(); ++v) {
      s.values.push_back(YAML::Clone(values.yaml()[v]));
      s.labels.push_back(flow_text(values.yaml()[v]));
    }
    for (const SearchParameter& other : space.parameters) {
      if (other.name() == s.name()) p.fail("key", "parameter " + s.name() + " declared twice");
    }
    space.parameters.push_back(std::move(s));
  }
  return space;
}

ConfigNode with_values(const ConfigNode& root, const SearchSpace& space, const std::vector<std::size_t>& chosen,
                       const std::vector<std::size_t>& choice) {
  YAML::Node copy = YAML::Clone(root.yaml());
  for (std::size_t k = 0; k < chosen.size(); ++k) {
    const SearchParameter& p = space.parameters[chosen[k]];
    const std::vector<std::string> parts = split_key(p.where, p.key);
    YAML::Node node = pair_node(copy, p.pair);
    // reset() rebinds the handle; assignment would overwrite the node it refers to.
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node next;
      if (node.IsSequence() && is_index(parts[i]) && std::stoul(parts[i]) < node.size()) {
        next.reset(node[std::stoul(parts[i])]);
      } else if (node.IsMap() && node[parts[i]]) {
        next.reset(node[parts[i]]);
      } else {
        p.where.fail("key", "'" + parts[i] + "' of " + p.key + " is not in pair '" + p.pair + "'");
      }
      node.reset(next);
    }
    const std::string& last = parts.back();
    if (node.IsSequence() && is_index(last) && std::stoul(last) < node.size()) {
      node[std::stoul(last)] = YAML::Clone(p.values[choice[k]]);
    } else if (node.IsMap()) {
      node[last] = YAML::Clone(p.values[choice[k]]);
    } else {
      p.where.fail("key", "'" + last + "' of " + p.key + " cannot be set in pair '" + p.pair + "'");
    }
  }
  return ConfigNode(copy, root.file(), root.path());
}

std::string flight_day(const std::string& sequence) {
  static const std::regex day(R"(\d{4}-\d{2}-\d{2})");
  std::smatch m;
  return std::regex_search(sequence, m, day) ? m.str() : std::string();
}

}  // namespace vtol::alfa
