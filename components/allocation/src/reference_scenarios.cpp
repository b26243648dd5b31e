// Reference operating points, fault cases and setpoint sequences (see reference_scenarios.hpp).
#include "vtol/allocation/reference_scenarios.hpp"

#include "vtol/allocation/allocation_problem.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::allocation {

namespace {

// Sequence shapes: slow sinusoids, a different phase per actuator or axis.
constexpr double kTrackingRadPerStep = 0.2;
constexpr double kSaturatedRadPerStep = 0.3;
constexpr double kRateFraction = 0.4;            // tracking moves use 40 % of a rate limit per step
constexpr double kThrustAmplitudeFraction = 0.05;  // of maximum thrust
constexpr double kSaturatedAmplitude = 1.5;      // of the wrench scale, in every axis

double clamp_to(const vehicle::ActuatorInfo& a, double value) { return std::clamp(value, a.min, a.max); }

}  // namespace

OperatingPoint operating_point_at(const ActuatorVector& command, double dynamic_pressure_pa) {
  OperatingPoint op;
  op.rotor_thrust_n = command.head<kRotorCount>();
  op.tilt_rad = command.segment<kRotorCount>(kRotorCount);
  op.dynamic_pressure_pa = dynamic_pressure_pa;
  op.previous_command = command;
  return op;
}

std::vector<ReferenceOperatingPoint> reference_operating_points(const vehicle::VehicleDescription& vehicle) {
  const vehicle::EffectivenessModel model(vehicle);
  struct Shape {
    const char* name;
    FlightPhase phase;
    double tilt_rad;
    double vertical_weight_fraction;  // of the weight carried by the rotors' vertical thrust
    double airspeed_mps;
  };
  const double cruise_thrust_fraction = 0.1;
  const Shape shapes[] = {
      {"hover", FlightPhase::kMultirotor, 0.0, 1.0, 0.0},
      {"transition", FlightPhase::kTransitionToFixedWing, M_PI / 4, 0.5, vehicle.envelope.transition_airspeed_mps},
      {"cruise", FlightPhase::kFixedWing, M_PI / 2, 0.0, vehicle.envelope.cruise_airspeed_mps},
  };
  std::vector<ReferenceOperatingPoint> points;
  for (const Shape& s : shapes) {
    ReferenceOperatingPoint p;
    p.name = s.name;
    p.phase = s.phase;
    p.dynamic_pressure_pa = model.dynamic_pressure_pa(s.airspeed_mps);
    p.tilt_rad = s.tilt_rad;
    const double thrust_n = s.vertical_weight_fraction > 0.0
                                ? s.vertical_weight_fraction * vehicle.weight_n() / (kRotorCount * std::cos(s.tilt_rad))
                                : cruise_thrust_fraction * vehicle.weight_n() / kRotorCount;
    for (int r = 0; r < kRotorCount; ++r) {
      p.command[vehicle.thrust_index(r)] = clamp_to(vehicle.actuators[vehicle.thrust_index(r)], thrust_n);
      p.command[vehicle.tilt_index(r)] = clamp_to(vehicle.actuators[vehicle.tilt_index(r)], s.tilt_rad);
    }
    for (int k = 0; k < kSurfaceCount; ++k) {
      p.command[vehicle.surface_index(k)] = clamp_to(vehicle.actuators[vehicle.surface_index(k)], 0.0);
    }
    p.tilt_rad = p.command[vehicle.tilt_index(0)];
    points.push_back(p);
  }
  return points;
}

std::vector<FaultCase> single_failure_cases(const vehicle::VehicleDescription& vehicle,
                                            const ReferenceOperatingPoint& point) {
  const double lock_offset_rad = 0.1, surface_lock_rad = 0.2;
  std::vector<FaultCase> cases{{"healthy", {}}};
  for (int i = 0; i < vehicle.actuator_count(); ++i) {
    const vehicle::ActuatorInfo& a = vehicle.actuators[i];
    FaultCase c;
    if (a.kind == vehicle::ActuatorKind::kRotorThrust) {
      c.name = "lost " + a.name;
      c.faults.add({i, FaultKind::kLoss, 0.0});
    } else {
      c.name = "locked " + a.name;
      const double stuck = a.kind == vehicle::ActuatorKind::kTilt ? point.command[i] + lock_offset_rad : surface_lock_rad;
      c.faults.add({i, FaultKind::kLock, clamp_to(a, stuck)});
    }
    cases.push_back(c);
  }
  return cases;
}

AllocationRequest sequence_request(const vehicle::VehicleDescription& vehicle, const vehicle::EffectivenessModel& model,
                                   const ReferenceOperatingPoint& point, const FaultCase& fault_case,
                                   SequenceKind kind, int step, double control_period_s,
                                   const ActuatorVector& previous_command) {
  AllocationRequest request;
  request.phase = point.phase;
  request.tilt_trim_rad = point.tilt_rad;
  request.operating_point = operating_point_at(previous_command, point.dynamic_pressure_pa);
  const FaultEffect effect = fault_effect(vehicle, fault_case.faults, 0.0, 0.0);
  const double q = point.dynamic_pressure_pa;
  if (kind == SequenceKind::kTracking) {
    // The exact wrench of a command that starts at the operating point and moves well
    // within the rate limits.
    ActuatorVector target = point.command;
    for (int i = 0; i < kActuatorCount; ++i) {
      const vehicle::ActuatorInfo& a = vehicle.actuators[i];
      const double amplitude = a.kind == vehicle::ActuatorKind::kRotorThrust
                                   ? kThrustAmplitudeFraction * a.max
                                   : kRateFraction * a.rate_limit_per_s * control_period_s / kTrackingRadPerStep;
      const double phase = 0.7 * i;
      target[i] = clamp_to(a, point.command[i] + amplitude * (std::sin(kTrackingRadPerStep * step + phase) - std::sin(phase)));
      if (effect.removed_mask & (1u << i)) target[i] = effect.fixed_value[i];
    }
    request.desired_wrench_body = model.wrench(target, q, effect.efficiency);
  } else {
    const Wrench scale = wrench_scale(vehicle);
    ActuatorVector base = point.command;
    for (int i = 0; i < kActuatorCount; ++i) {
      if (effect.removed_mask & (1u << i)) base[i] = effect.fixed_value[i];
    }
    request.desired_wrench_body = model.wrench(base, q, effect.efficiency);
    for (int j = 0; j < vehicle::kWrenchSize; ++j) {
      request.desired_wrench_body[j] += kSaturatedAmplitude * scale[j] * std::sin(kSaturatedRadPerStep * step + 1.1 * j);
    }
  }
  return request;
}

}  // namespace vtol::allocation
