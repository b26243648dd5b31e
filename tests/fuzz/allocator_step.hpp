// One allocator step from received samples, as AllocatorNode::try_solve runs it on a
// first step: request and feedback converted at the edge, the startup command, the
// measured operating point, the allocation (active-set solver: deterministic and fast).
// Shared by the WrenchSetpoint and SensorData targets.
#pragma once

#include <cmath>
#include <cstdlib>

#include "allocator_messages.hpp"
#include "fuzz_support.hpp"
#include "vtol/allocation/allocation_config.hpp"
#include "vtol/allocation/allocator.hpp"
#include "vtol/allocation/solve_clock.hpp"

namespace vtol::fuzz {

inline void allocate_first_step(const vtol_msg_WrenchSetpoint& wrench, const vtol_msg_SensorData& sensors) {
  using namespace vtol::allocation;
  static const AllocationConfig config = load_allocation_config(repo_path("config/allocation/allocation.yaml"));
  static const SteadySolveClock clock;
  const auto& vehicle = tiltrotor();
  Allocator allocator(vehicle, config, clock, SolverKind::kActiveSet);
  AllocationRequest request = request_of(wrench);
  const ActuatorFeedback feedback = feedback_of(sensors);
  const ActuatorVector previous = startup_command(vehicle, config, request.phase, request.tilt_trim_rad, feedback);
  request.operating_point = measured_operating_point(vehicle, allocator.model(), feedback, air_of(sensors), previous);
  const AllocationResult& result = allocator.allocate(request, FaultSet{});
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
