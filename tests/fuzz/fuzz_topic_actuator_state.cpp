// Fuzz target: a sequence of ActuatorState samples at the sensing node's edge, each with a
// nominal VehicleState of the same step, through the sensor model (sensing_step.hpp).
#include <cstddef>
#include <cstdint>

#include "sensing_step.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using vtol::fuzz::SensingStep;
  SensingStep sensing;
  vtol::fuzz::for_each_truth<vtol_msg_ActuatorState>(data, size, vtol_msg_ActuatorState_desc,
      [&](const vtol_msg_ActuatorState& a, std::uint64_t k) { sensing.step(SensingStep::nominal_vehicle(k), a); });
  return 0;
}
