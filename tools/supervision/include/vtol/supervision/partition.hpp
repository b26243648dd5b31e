// A hardware-in-the-loop partition map (deploy/hil/*.yaml): which host runs which component
// of a run, and each host's own address (its Cyclone DDS unicast peer). Every component of a
// run is on exactly one host.
//
// It is the map only: making the hosts (network namespaces), their Cyclone configs and
// starting each component on its host is deploy/run.sh's (docs/DEPLOYMENT.md).
#pragma once

#include <string>
#include <vector>

#include "vtol/common/config.hpp"

namespace vtol::supervision {

struct PartitionHost {
  std::string name;                     // [a-z0-9_]+: it names the host's network namespace
  std::string address;                  // dotted IPv4, unique in the map
  std::vector<std::string> components;  // names of supervised_components()
};

std::vector<PartitionHost> parse_partition(const ConfigNode& root);
std::vector<PartitionHost> load_partition(const std::string& path);

}  // namespace vtol::supervision
