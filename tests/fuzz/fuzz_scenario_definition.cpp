// Fuzz target: the scenario reader (config/scenarios/*.yaml, components/scenario). Paths
// in the text resolve against the repository's config/ (the seeds name real sim files),
// so the mission and the sim file's start are checked too. Bad text is a ConfigError.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "vtol/scenario/scenario_definition.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto d = vtol::scenario::parse_scenario_definition(vtol::ConfigNode::parse(text, "fuzz.yaml"));
    if (d.mission.waypoints.empty() || d.name.empty()) std::abort();
  } catch (const vtol::ConfigError&) {
  }
  return 0;
}
