// Fuzz target: the plant's scenario reader (config/sim/*.yaml, sim/src/scenario.cpp)
// against the repository's vehicle. Bad text is a ConfigError; an accepted scenario has
// only faults the plant accepts and finite numbers.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"
#include "vtol/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& vehicle = vtol::fuzz::tiltrotor();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vtol::sim::Scenario s = vtol::sim::parse_scenario(vtol::ConfigNode::parse(text, "fuzz.yaml"), vehicle);
    for (const auto& f : s.faults) {
      if (vtol::sim::check_fault(f, vehicle) != vtol::sim::InjectResult::kAccepted) std::abort();
    }
    if (!std::isfinite(s.duration_s) || !s.initial.position_ned_m.allFinite() || !s.initial.actuators.allFinite()) std::abort();
  } catch (const vtol::ConfigError&) {
  }
  return 0;
}
