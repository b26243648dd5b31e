// The allocation problem of one control step, in normalised form, as every solver sees it.
//
// Eq. (1)-(2) of the allocation paper, min (u-u_trim)' R (u-u_trim) s.t. B u = v and actuator
// limits, with a change penalty from the previous command and the wrench equality made a
// prioritised penalty so that every setpoint has a solution (weighted least squares,
// Haerkegaard 2002: with a large tracking weight it is exact where the wrench is achievable
// and tracks it by axis priority where it is not):
//
//   min_x  sum_i w_i (x_i - xt_i)^2 + d_i (x_i - xp_i)^2 + sum_j s_j^2
//   s.t.   Bn x + diag(sigma) s = vn,        lo <= x <= hi
//
// x = u ./ range per actuator (thrust N / max thrust, angles / their range), so every
// actuator counts alike; Bn = S^-1 B diag(range) with S the wrench scale (weight for forces,
// weight x largest rotor arm for moments); vn = S^-1 (v - c), c the wrench of the
// linearisation that the free actuators do not change (stuck and lost actuators included);
// sigma_j = 1 / sqrt(gamma p_j) with tracking penalty gamma and axis priority p_j.
// lo/hi intersect position limits with the rate limits over one control step.
// Removed actuators have zero columns and lo = hi = their (rate-limited) park command.
// w_i grows for a surface in still air and the tilt of an idle rotor (config
// `weak_actuators`): they hold their trim instead of following a saturated axis to a stop.
// xt_i of an idle rotor's tilt is, after a saturated step and where the config says, the
// tilt at which its thrust would cut the unmet wrench (idle_tilt_aim.hpp), not the schedule.
// It builds numbers; solving is the solvers' business.
#pragma once

#include <array>
#include <cstdint>

#include "vtol/allocation/allocation_config.hpp"
#include "vtol/allocation/allocation_types.hpp"
#include "vtol/allocation/fault_set.hpp"
#include "vtol/allocation/tilt_trim_override.hpp"
#include "vtol/vehicle/effectiveness.hpp"

namespace vtol::allocation {

using NormalisedMatrix = Eigen::Matrix<double, vehicle::kWrenchSize, kActuatorCount>;

struct AllocationProblem {
  // Free (allocated) actuators, in actuator order.
  int free_count = 0;
  std::array<int, kActuatorCount> free_index{};
  std::uint32_t removed_mask = 0;

  ActuatorVector range = ActuatorVector::Ones();  // u = range .* x
  ActuatorVector lo = ActuatorVector::Zero();     // normalised window (position and rate limits)
  ActuatorVector hi = ActuatorVector::Zero();
  ActuatorVector x_trim = ActuatorVector::Zero();
  ActuatorVector x_previous = ActuatorVector::Zero();
  ActuatorVector trim_weight = ActuatorVector::Zero();    // w_i
  ActuatorVector change_weight = ActuatorVector::Zero();  // d_i
  NormalisedMatrix b_normalised = NormalisedMatrix::Zero();
  Wrench v_normalised = Wrench::Zero();
  Wrench sigma = Wrench::Ones();         // slack scale per axis
  Wrench wrench_scale = Wrench::Ones();  // S

  // Physical side: the linearisation and the exact model (for the nonlinear formulation).
  Wrench desired_wrench = Wrench::Zero();
  vehicle::EffectivenessMatrix b = vehicle::EffectivenessMatrix::Zero();  // removed columns zero
  Wrench wrench_offset = Wrench::Zero();  // c: linear model wrench = c + b u
  ActuatorVector fixed_value = ActuatorVector::Zero();  // physical value of removed actuators
  vehicle::ActuatorEfficiency efficiency;
  double dynamic_pressure_pa = 0.0;
  const vehicle::EffectivenessModel* model = nullptr;

  bool is_free(int actuator) const { return !(removed_mask & (1u << actuator)); }
  ActuatorVector command(const ActuatorVector& x) const { return range.cwiseProduct(x); }
  ActuatorVector clamp_to_window(const ActuatorVector& x) const { return x.cwiseMax(lo).cwiseMin(hi); }
  // Normalised wrench error vn - Bn x of the linearised model.
  Wrench normalised_residual(const ActuatorVector& x) const { return v_normalised - b_normalised * x; }
  // Bit i set when free actuator i is within `tolerance` (normalised) of a window bound.
  std::uint32_t active_bounds(const ActuatorVector& x, double tolerance) const;
  // Objective with the slack eliminated (s_j = residual_j / sigma_j).
  double objective(const ActuatorVector& x) const;
  // The same objective with the exact wrench in place of the linearised one (what the
  // nonlinear formulation minimises).
  double exact_objective(const ActuatorVector& x) const;
  // Gradient of objective() with respect to x (removed entries are not meaningful).
  ActuatorVector objective_gradient(const ActuatorVector& x) const;
  // Linearised and exact wrench of a command (removed actuators at their physical value).
  Wrench linear_wrench(const ActuatorVector& command) const { return wrench_offset + b * command; }
  Wrench exact_wrench(const ActuatorVector& command) const;
  // Full command vector of the exact model: free entries from `command`, removed fixed.
  ActuatorVector physical_command(const ActuatorVector& command) const;
};

// The wrench scale S: the weight for forces, the weight at the largest rotor arm for moments.
Wrench wrench_scale(const vehicle::VehicleDescription& vehicle);

class AllocationProblemBuilder {
 public:
  AllocationProblemBuilder(const vehicle::VehicleDescription& vehicle, const vehicle::EffectivenessModel& model,
                           const AllocationConfig& config);

  // Fills `problem` for one step (no allocation). The request must be finite. `tilt_trims`
  // replaces the scheduled tilt trim of the rotors it aims (idle_tilt_aim.hpp);
  // `after_unmet_moment` (the last step left a moment unmet) caps the change weights.
  void build(const AllocationRequest& request, const FaultEffect& faults, const TiltTrimOverride& tilt_trims,
             bool after_unmet_moment, AllocationProblem& problem) const;

 private:
  const vehicle::VehicleDescription& vehicle_;
  const vehicle::EffectivenessModel& model_;
  const AllocationConfig& config_;
  ActuatorVector min_, max_, rate_limit_;
  ActuatorVector range_;
  ActuatorVector trim_weight_;
  std::array<ActuatorVector, kFlightPhaseCount> change_weight_;  // by flight phase
  Wrench wrench_scale_;
};

}  // namespace vtol::allocation
