// Fuzz target: WrenchSetpoint samples at the allocator's edge (request_of), solved on a
// first step with no actuator feedback and still air (allocator_step.hpp).
#include <cstddef>
#include <cstdint>

#include "allocator_step.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vtol_msg_WrenchSetpoint wrench;
  if (!vtol::fuzz::sample_from_cdr(data, size, vtol_msg_WrenchSetpoint_desc, wrench)) return 0;
  vtol::fuzz::allocate_first_step(wrench, vtol_msg_SensorData{});
  return 0;
}
