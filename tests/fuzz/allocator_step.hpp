// One allocator step from received samples, as AllocatorNode::step runs it on a first
// step: the request and the sensor sample converted at the edge, then StepAllocator (the
// startup command, the measured operating point, the allocation; active-set solver:
// deterministic and fast).
// Shared by the WrenchSetpoint and SensorData targets.
#pragma once

#include <cmath>
#include <cstdlib>

#include "allocator_messages.hpp"
#include "fuzz_support.hpp"
#include "sensing_messages.hpp"
#include "vtol/allocation/allocation_config.hpp"
#include "vtol/allocation/solve_clock.hpp"
#include "vtol/allocation/step_allocator.hpp"

namespace vtol::fuzz {

inline void allocate_first_step(const vtol_msg_WrenchSetpoint& wrench, const vtol_msg_SensorData& sensors) {
  using namespace vtol::allocation;
  static const AllocationConfig config = load_allocation_config(repo_path("config/allocation/allocation.yaml"));
  static const SteadySolveClock clock;
  const auto& vehicle = tiltrotor();
  StepAllocator allocator(vehicle, config, clock, SolverKind::kActiveSet);
  const AllocationRequest request = request_of(wrench);
  const AllocationResult& result = allocator.step(request.desired_wrench_body, request.phase, request.tilt_trim_rad,
                                                  sensing::from_message(sensors), FaultSet{});
  // Whatever arrived, the command sent to the plant is finite and within the limits.
  for (int i = 0; i < kActuatorCount; ++i) {
    const double u = result.command[i];
    if (!std::isfinite(u) || u < vehicle.actuators[i].min - 1e-9 || u > vehicle.actuators[i].max + 1e-9) std::abort();
  }
}

// A hover request: the weight upward, multirotor phase, rotors vertical.
inline vtol_msg_WrenchSetpoint hover_wrench() {
  vtol_msg_WrenchSetpoint w{};
  w.phase = vtol_msg_PHASE_MULTIROTOR;
  w.force_body_n[2] = -tiltrotor().weight_n();
  return w;
}

}  // namespace vtol::fuzz
