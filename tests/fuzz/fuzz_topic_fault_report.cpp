// Fuzz target: FaultReport samples at the allocator's edge (to_fault_set,
// then validate_fault_set against the vehicle, as AllocatorNode::on_fault_report does),
// and the effect of an accepted set on the allocation problem (fault_effect).
#include <cstddef>
#include <cstdint>
#include <string>

#include "allocator_messages.hpp"
#include "fuzz_support.hpp"
#include "vtol/allocation/fault_set.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vtol::allocation;
  const auto& vehicle = vtol::fuzz::tiltrotor();
  vtol_msg_FaultReport report;
  if (!vtol::fuzz::sample_from_cdr(data, size, vtol_msg_FaultReport_desc, report)) return 0;
  std::string reason;
  const std::optional<FaultSet> set = to_fault_set(report, reason);
  if (!set) return 0;
  if (!validate_fault_set(vehicle, *set).valid) return 0;
  // What the node logs for an accepted set, and what the allocator derives from it.
  std::string text = std::string(report.header.source);
  for (int i = 0; i < set->count; ++i) text += vehicle.actuators[set->faults[i].actuator].name;
  (void)fault_effect(vehicle, *set, 0.0, 0.0);
  return 0;
}
