// Partition map reader (see partition.hpp).
#include "vtol/supervision/partition.hpp"

#include <algorithm>
#include <map>
#include <regex>

#include "vtol/supervision/restart_policy.hpp"

namespace vtol::supervision {
namespace {

bool is_ipv4(const std::string& text) {
  static const std::regex dotted(R"((\d{1,3})\.(\d{1,3})\.(\d{1,3})\.(\d{1,3}))");
  std::smatch m;
  if (!std::regex_match(text, m, dotted)) return false;
  for (std::size_t i = 1; i <= 4; ++i) {
    if (std::stoi(m[i].str()) > 255) return false;
  }
  return true;
}

}  // namespace

std::vector<PartitionHost> parse_partition(const ConfigNode& root) {
  root.allow_only({"hosts"});
  const ConfigNode hosts = root["hosts"];
  if (!hosts.is_map() || hosts.size() == 0) root.fail("hosts", "must map each host's name to its address and components");
  static const std::regex host_name("[a-z0-9_]+");
  std::map<std::string, std::string> host_of;  // component -> host
  std::vector<PartitionHost> out;
  for (const std::string& name : hosts.keys()) {
    const ConfigNode h = hosts[name];
    if (!std::regex_match(name, host_name)) hosts.fail(name, "a host name is lower-case letters, digits and '_'");
    h.allow_only({"address", "components"});
    PartitionHost host{name, h.get_string("address"), {}};
    if (!is_ipv4(host.address)) h.fail("address", "must be a dotted IPv4 address, got '" + host.address + "'");
    for (const PartitionHost& other : out) {
      if (other.address == host.address) h.fail("address", host.address + " is host " + other.name + "'s address too");
    }
    const ConfigNode components = h["components"];
    if (!components.is_sequence()) h.fail("components", "must be a list of component names");
    const auto& known = supervised_components();
    for (std::size_t i = 0; i < components.size(); ++i) {
      const std::string c = components.at(i).as_string();
      if (std::find(known.begin(), known.end(), c) == known.end()) h.fail("components", "unknown component '" + c + "'");
      if (host_of.count(c)) h.fail("components", "'" + c + "' is already on host " + host_of[c]);
      host_of[c] = name;
      host.components.push_back(c);
    }
    out.push_back(host);
  }
  for (const std::string& c : supervised_components()) {
    if (!host_of.count(c)) root.fail("hosts", "no host runs '" + c + "': every component of a run is on one host");
  }
  return out;
}

std::vector<PartitionHost> load_partition(const std::string& path) { return parse_partition(ConfigNode::load_file(path)); }

}  // namespace vtol::supervision
