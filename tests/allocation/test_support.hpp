// Shared fixtures of the allocation suite: the repository's vehicle and allocation config,
// a scripted clock, and feasible setpoints built from the problem's own model.
#pragma once

#include <gtest/gtest.h>

#include <random>

#include "vtol/allocation/allocator.hpp"
#include "vtol/allocation/reference_scenarios.hpp"

namespace vtol::allocation::testing {

// A clock that advances by a fixed step every time it is read.
class ScriptedClock final : public SolveClock {
 public:
  explicit ScriptedClock(std::int64_t step_ns = 0) : step_ns_(step_ns) {}
  std::int64_t now_ns() const override { return now_ += step_ns_; }

 private:
  std::int64_t step_ns_;
  mutable std::int64_t now_ = 0;
};

inline const vehicle::VehicleDescription& test_vehicle() {
  static const vehicle::VehicleDescription v = vehicle::load_vehicle(vehicle::kDefaultVehicleFile);
  return v;
}

// The repository's config with an unbounded time budget (tests do not time solves).
inline AllocationConfig test_config() {
  AllocationConfig c = load_allocation_config(kDefaultAllocationFile);
  c.solve_budget_us = 1e9;
  return c;
}

// A request at a reference operating point, linearised about `previous`.
inline AllocationRequest request_at(const ReferenceOperatingPoint& point, const ActuatorVector& previous,
                                    const Wrench& desired) {
  AllocationRequest r;
  r.phase = point.phase;
  r.tilt_trim_rad = point.tilt_rad;
  r.operating_point = operating_point_at(previous, point.dynamic_pressure_pa);
  r.desired_wrench_body = desired;
  return r;
}

// The problem the allocator will build for a request (its model does not depend on the
// desired wrench), so a test can make a setpoint the actuators can certainly reach.
inline AllocationProblem problem_for(const AllocationConfig& config, const AllocationRequest& request,
                                     const FaultSet& faults) {
  const vehicle::VehicleDescription& v = test_vehicle();
  static const vehicle::EffectivenessModel model(v);
  AllocationProblem p;
  AllocationProblemBuilder(v, model, config)
      .build(request, fault_effect(v, faults, config.lost_rotor_tilt_rad, config.surface_trim_rad), TiltTrimOverride(), false, p);
  return p;
}

// A random command within the window of `p` (a fraction `reach` of it around the middle).
inline ActuatorVector random_command_in_window(const AllocationProblem& p, std::mt19937& rng, double reach) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  ActuatorVector x;
  for (int i = 0; i < kActuatorCount; ++i) {
    const double mid = 0.5 * (p.lo[i] + p.hi[i]), half = 0.5 * (p.hi[i] - p.lo[i]);
    x[i] = mid + reach * half * unit(rng);
  }
  return p.command(x);
}

// Normalised wrench error (per axis, by the vehicle's wrench scale).
inline double normalised_error(const AllocationProblem& p, const Wrench& a, const Wrench& b) {
  return (a - b).cwiseQuotient(p.wrench_scale).lpNorm<Eigen::Infinity>();
}

inline const char* outcome_name(SolveOutcome o) {
  switch (o) {
    case SolveOutcome::kOptimal: return "optimal";
    case SolveOutcome::kSaturated: return "saturated";
    case SolveOutcome::kDeadline: return "deadline";
    case SolveOutcome::kFailed: return "failed";
  }
  return "?";
}

}  // namespace vtol::allocation::testing
