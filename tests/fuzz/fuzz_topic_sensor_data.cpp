// Fuzz target: SensorData samples at the allocator's edge (sensing's codec, StepAllocator): actuator
// feedback and airspeed become the startup command and the operating point of a hover
// request's first step (allocator_step.hpp).
#include <cstddef>
#include <cstdint>

#include "allocator_step.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vtol_msg_SensorData sensors;
  if (!vtol::fuzz::sample_from_cdr(data, size, vtol_msg_SensorData_desc, sensors)) return 0;
  vtol::fuzz::allocate_first_step(vtol::fuzz::hover_wrench(), sensors);
  return 0;
}
