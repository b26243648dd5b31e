// Builds the normalised allocation problem of one step (see allocation_problem.hpp).
#include "vtol/allocation/allocation_problem.hpp"

#include <algorithm>
#include <cmath>

#include "vtol/allocation/measured_operating_point.hpp"

namespace vtol::allocation {

double AllocationProblem::objective(const ActuatorVector& x) const {
  const ActuatorVector dt = x - x_trim, dp = x - x_previous;
  const Wrench slack = normalised_residual(x).cwiseQuotient(sigma);
  return trim_weight.dot(dt.cwiseAbs2()) + change_weight.dot(dp.cwiseAbs2()) + slack.squaredNorm();
}

double AllocationProblem::exact_objective(const ActuatorVector& x) const {
  const ActuatorVector dt = x - x_trim, dp = x - x_previous;
  const Wrench slack = (desired_wrench - exact_wrench(command(x))).cwiseQuotient(wrench_scale).cwiseQuotient(sigma);
  return trim_weight.dot(dt.cwiseAbs2()) + change_weight.dot(dp.cwiseAbs2()) + slack.squaredNorm();
}

ActuatorVector AllocationProblem::objective_gradient(const ActuatorVector& x) const {
  const Wrench weighted = normalised_residual(x).cwiseQuotient(sigma.cwiseAbs2());
  return 2.0 * (trim_weight.cwiseProduct(x - x_trim) + change_weight.cwiseProduct(x - x_previous)) -
         2.0 * b_normalised.transpose() * weighted;
}

std::uint32_t AllocationProblem::active_bounds(const ActuatorVector& x, double tolerance) const {
  std::uint32_t mask = 0;
  for (int k = 0; k < free_count; ++k) {
    const int i = free_index[k];
    if (x[i] - lo[i] <= tolerance || hi[i] - x[i] <= tolerance) mask |= 1u << i;
  }
  return mask;
}

ActuatorVector AllocationProblem::physical_command(const ActuatorVector& command) const {
  ActuatorVector u = command;
  for (int i = 0; i < kActuatorCount; ++i) {
    if (!is_free(i)) u[i] = fixed_value[i];
  }
  return u;
}

Wrench AllocationProblem::exact_wrench(const ActuatorVector& command) const {
  return model->wrench(physical_command(command), dynamic_pressure_pa, efficiency);
}

Wrench wrench_scale(const vehicle::VehicleDescription& vehicle) {
  double arm_m = 0.0;
  for (const auto& r : vehicle.rotors) arm_m = std::max(arm_m, r.position_body_m.head<2>().norm());
  Wrench s;
  s << Eigen::Vector3d::Constant(vehicle.weight_n()), Eigen::Vector3d::Constant(vehicle.weight_n() * arm_m);
  return s;
}

AllocationProblemBuilder::AllocationProblemBuilder(const vehicle::VehicleDescription& vehicle,
                                                   const vehicle::EffectivenessModel& model,
                                                   const AllocationConfig& config)
    : vehicle_(vehicle), model_(model), config_(config) {
  for (int i = 0; i < kActuatorCount; ++i) {
    const vehicle::ActuatorInfo& a = vehicle.actuators[i];
    min_[i] = a.min;
    max_[i] = a.max;
    rate_limit_[i] = a.rate_limit_per_s;
    range_[i] = a.max - a.min;
    const auto of_kind = [&a](const KindWeights& w) {
      return a.kind == vehicle::ActuatorKind::kRotorThrust ? w.rotor_thrust
             : a.kind == vehicle::ActuatorKind::kTilt      ? w.tilt
                                                           : w.surface;
    };
    trim_weight_[i] = of_kind(config.trim_weight);
    for (int p = 0; p < kFlightPhaseCount; ++p) change_weight_[p][i] = of_kind(config.change_weight[p]);
  }
  wrench_scale_ = wrench_scale(vehicle);
}

void AllocationProblemBuilder::build(const AllocationRequest& request, const FaultEffect& faults,
                                     const TiltTrimOverride& tilt_trims, bool after_unmet_moment,
                                     AllocationProblem& p) const {
  const OperatingPoint& op = request.operating_point;
  const double dt_s = config_.control_period_s;
  p.removed_mask = faults.removed_mask;
  p.efficiency = faults.efficiency;
  p.fixed_value = faults.fixed_value;
  p.dynamic_pressure_pa = op.dynamic_pressure_pa;
  p.model = &model_;
  p.desired_wrench = request.desired_wrench_body;
  p.range = range_;
  p.wrench_scale = wrench_scale_;
  for (int j = 0; j < 6; ++j) p.sigma[j] = 1.0 / std::sqrt(config_.tracking_penalty * config_.axis_priority[j]);

  ActuatorVector u_trim = trim_command(vehicle_, config_, request.phase, request.tilt_trim_rad, faults.efficiency);
  for (int r = 0; r < kRotorCount; ++r) {
    const int tilt = vehicle_.tilt_index(r);
    if (tilt_trims.aimed[r]) u_trim[tilt] = std::clamp(tilt_trims.tilt_rad[r], min_[tilt], max_[tilt]);
  }
  ActuatorVector u0;
  for (int r = 0; r < kRotorCount; ++r) {
    u0[vehicle_.thrust_index(r)] = op.rotor_thrust_n[r];
    u0[vehicle_.tilt_index(r)] = op.tilt_rad[r];
  }
  for (int s = 0; s < kSurfaceCount; ++s) u0[vehicle_.surface_index(s)] = 0.0;  // surfaces enter linearly: any point will do
  u0 = u0.cwiseMax(min_).cwiseMin(max_);

  p.free_count = 0;
  for (int i = 0; i < kActuatorCount; ++i) {
    const double prev = std::clamp(op.previous_command[i], min_[i], max_[i]);
    const double step = rate_limit_[i] * dt_s;  // infinite for rotor thrust
    const double lo = std::max(min_[i], prev - step), hi = std::min(max_[i], prev + step);
    p.x_previous[i] = prev / range_[i];
    p.x_trim[i] = u_trim[i] / range_[i];
    if (p.is_free(i)) {
      p.free_index[p.free_count++] = i;
      p.lo[i] = lo / range_[i];
      p.hi[i] = hi / range_[i];
      p.trim_weight[i] = trim_weight_[i];
      p.change_weight[i] = change_weight_[static_cast<int>(request.phase)][i];
      if (after_unmet_moment) p.change_weight[i] = std::min(p.change_weight[i], config_.unmet_moment_change_weight_cap);
    } else {
      // The park command approaches its target within the rate limit; physics uses fixed_value.
      p.lo[i] = p.hi[i] = std::clamp(faults.park_command[i], lo, hi) / range_[i];
      p.trim_weight[i] = p.change_weight[i] = 0.0;
      u0[i] = faults.fixed_value[i];
    }
  }

  // Linearise about u0 with the faults applied; removed columns go into the offset c.
  p.b = model_.matrix(u0, op.dynamic_pressure_pa, faults.efficiency);
  for (int i = 0; i < kActuatorCount; ++i) {
    if (!p.is_free(i)) p.b.col(i).setZero();
  }
  p.wrench_offset = model_.wrench(u0, op.dynamic_pressure_pa, faults.efficiency) - p.b * u0;
  const Wrench inverse_scale = wrench_scale_.cwiseInverse();
  p.b_normalised = inverse_scale.asDiagonal() * p.b * range_.asDiagonal();
  p.v_normalised = inverse_scale.cwiseProduct(request.desired_wrench_body - p.wrench_offset);

  // Weak actuators hold their trim, weak surfaces also their last command (allocation_config.hpp).
  const auto hold = [&](int i, double shortfall, double trim_weight, double change_weight) {
    if (!p.is_free(i) || shortfall <= 0.0) return;
    p.trim_weight[i] += trim_weight * shortfall * shortfall;
    p.change_weight[i] += change_weight * shortfall * shortfall;
  };
  const double authority = config_.surface_authority[static_cast<int>(request.phase)];
  if (authority > 0.0) {
    for (int s = 0; s < kSurfaceCount; ++s) {
      const int i = vehicle_.surface_index(s);
      hold(i, 1.0 - p.b_normalised.col(i).cwiseAbs().maxCoeff() / authority, config_.surface_hold_weight,
           config_.surface_change_hold_weight);
    }
  }
  const double idle_n = idle_thrust_n(vehicle_, config_, request.phase, faults.efficiency);
  if (idle_n > 0.0) {
    for (int r = 0; r < kRotorCount; ++r) {
      hold(vehicle_.tilt_index(r), 1.0 - u0[vehicle_.thrust_index(r)] / idle_n,
           config_.idle_tilt_hold_weight[static_cast<int>(request.phase)], 0.0);
    }
  }
}

}  // namespace vtol::allocation
