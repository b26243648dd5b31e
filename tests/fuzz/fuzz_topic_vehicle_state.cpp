// Fuzz target: a sequence of VehicleState samples at the sensing node's edge, each with a
// nominal ActuatorState, through the sensor model (sensing_step.hpp).
#include <cstddef>
#include <cstdint>

#include "sensing_step.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using vtol::fuzz::SensingStep;
  SensingStep sensing;
  vtol::fuzz::for_each_truth<vtol_msg_VehicleState>(data, size, vtol_msg_VehicleState_desc,
      [&](const vtol_msg_VehicleState& v, std::uint64_t k) { sensing.step(v, SensingStep::nominal_actuators(k)); });
  return 0;
}
