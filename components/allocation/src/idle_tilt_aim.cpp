// Aim of an idle rotor's tilt (see idle_tilt_aim.hpp).
#include "vtol/allocation/idle_tilt_aim.hpp"

#include <algorithm>
#include <cmath>

#include "vtol/allocation/measured_operating_point.hpp"

namespace vtol::allocation {

TiltTrimOverride aim_idle_tilts(const vehicle::VehicleDescription& vehicle, const vehicle::EffectivenessModel& model,
                                const AllocationConfig& config, FlightPhase phase, const AllocationProblem& solved,
                                const ActuatorVector& x) {
  TiltTrimOverride aim;
  const double idle_n = idle_thrust_n(vehicle, config, phase, solved.efficiency);
  if (!config.idle_tilt_aim[static_cast<std::size_t>(phase)] || idle_n <= 0.0) return aim;
  const Wrench error = solved.normalised_residual(x);
  if (error.lpNorm<Eigen::Infinity>() <= config.saturation_tolerance) return aim;
  // lambda = W s in the normalised wrench, divided once more by the scale to act on newtons.
  const Wrench lambda = error.cwiseQuotient(solved.sigma.cwiseAbs2()).cwiseQuotient(solved.wrench_scale);
  const ActuatorVector u = solved.command(x);
  // A rotor stranded beside working ones. With every rotor idle the vehicle flies on its wing
  // by the schedule (the start of a back-transition brakes on drag until the tilts come up):
  // turning the rotors there is the controller's decision, not the allocator's.
  bool any_working = false;
  for (int r = 0; r < kRotorCount; ++r) any_working |= u[vehicle.thrust_index(r)] >= idle_n;
  if (!any_working) return aim;
  for (int r = 0; r < kRotorCount; ++r) {
    const int thrust = vehicle.thrust_index(r), tilt = vehicle.tilt_index(r);
    if (!solved.is_free(thrust) || !solved.is_free(tilt) || solved.efficiency.rotor[r] <= 0.0 || u[thrust] >= idle_n) continue;
    // lambda' g(t) = a sin t + b cos t: its maximum over the servo's range is at atan2(a, b)
    // when that lies inside, else at the nearer end.
    const double a = lambda.dot(model.rotor_unit_wrench(r, 0.5 * M_PI));
    const double b = lambda.dot(model.rotor_unit_wrench(r, 0.0));
    const double lo = vehicle.actuators[tilt].min, hi = vehicle.actuators[tilt].max;
    double best_rad = lo, best = -1.0;
    for (const double t : {std::clamp(std::atan2(a, b), lo, hi), lo, hi}) {
      const double gain = a * std::sin(t) + b * std::cos(t);
      if (gain > best) {
        best = gain;
        best_rad = t;
      }
    }
    if (best <= 0.0) continue;
    aim.aimed[r] = true;
    aim.tilt_rad[r] = best_rad;
  }
  return aim;
}

}  // namespace vtol::allocation
