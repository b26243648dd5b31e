// Fuzz target: the vehicle description reader (config/vehicle/*.yaml,
// components/vehicle). Bad text is a ConfigError; a description that is accepted must be
// one the flight code can index (12..16 actuators named, limits ordered and finite).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "vtol/common/config.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vtol::vehicle::VehicleDescription v = vtol::vehicle::parse_vehicle(vtol::ConfigNode::parse(text, "fuzz.yaml"));
    if (v.actuator_count() > 16 || v.rotors.empty()) std::abort();
    for (const auto& a : v.actuators) {
      if (!(a.min < a.max) || !std::isfinite(a.min) || !std::isfinite(a.max)) std::abort();
      if (v.actuator_index(a.name) < 0) std::abort();
    }
    if (!std::isfinite(v.weight_n())) std::abort();
  } catch (const vtol::ConfigError&) {
  }
  return 0;
}
