// Fuzz target: FaultInjection samples at the plant node's edge (sim::from_message), then
// the plant's own check against the vehicle (sim::check_fault), which decides whether the
// fault is injected.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "plant_messages.hpp"
#include "vtol/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vtol_msg_FaultInjection message;
  if (!vtol::fuzz::sample_from_cdr(data, size, vtol_msg_FaultInjection_desc, message)) return 0;
  const vtol::sim::ActuatorFault fault = vtol::sim::from_message(message);
  (void)vtol::sim::describe(vtol::sim::check_fault(fault, vtol::fuzz::tiltrotor()));
  return 0;
}
