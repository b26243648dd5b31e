// Allocation settings read from config/allocation/*.yaml: the solver, the weights of the
// problem (Eq. 1-2 of the allocation paper), axis priorities, trims, budgets and solver
// options. Every field is required and range-checked; errors name file, line and field.
// It holds numbers only; how they are used is in allocation_problem.hpp and the solvers.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "vtol/allocation/allocation_types.hpp"
#include "vtol/common/config.hpp"

namespace vtol::allocation {

// Weight per actuator kind, applied to each actuator normalised by its range.
struct KindWeights {
  double rotor_thrust = 1.0;
  double tilt = 1.0;
  double surface = 1.0;
};

// An Ipopt option by name, as Ipopt types it.
struct IpoptOption {
  enum class Type { kString, kInteger, kNumber };
  std::string name;
  Type type = Type::kString;
  std::string string_value;
  long integer_value = 0;
  double number_value = 0.0;
};

// Ipopt's warm start for the re-linearised pass of a step: it starts at the first pass's
// primal-dual solution, nearly optimal for a problem that differs only about the rotors'
// tilts (their columns, an idle rotor's tilt hold; Allocator::relinearise).
struct IpoptRelinearisedStart {
  double mu_init = 1e-9;
  double warm_start_bound_push = 1e-9;  // also Ipopt's warm_start_bound_frac
  double warm_start_mult_bound_push = 1e-9;
};

struct IpoptSettings {
  std::string source_file;    // config file and section it came from, for error messages
  std::string section;
  std::string linear_solver = "dense_ldl";  // "dense_ldl" (our LDL^T behind the MA27 interface) or "mumps"
  bool tuned = true;          // false: Ipopt's defaults (only printing switched off)
  double tol = 1e-8;
  int max_iter = 100;
  bool warm_start = true;
  bool mehrotra = false;      // predictor-corrector (adaptive mu); only for the convex problem
  std::string mu_strategy = "monotone";
  double mu_init = 1e-7;
  double warm_start_bound_push = 1e-3;
  double warm_start_mult_bound_push = 1e-3;
  IpoptRelinearisedStart relinearised;  // the linearised problem only ("ipopt")
  std::vector<IpoptOption> options;  // further Ipopt options, passed through by name
};

struct AllocationConfig {
  std::string source_file;
  SolverKind solver = SolverKind::kIpopt;
  double control_period_s = 0.004;   // rate limits act over one step
  double airspeed_time_constant_s = 0.0;  // the dynamic pressure's airspeed (sensing::AirspeedFilter)
  double solve_budget_us = 2000.0;   // deadline of one solve
  KindWeights trim_weight;           // R of Eq. 1
  // Penalty on the change from the previous command, by flight phase. Wing-borne a tilt
  // turns a propeller of a few newtons: per radian it makes little wrench, so a light
  // penalty let the moment demand's step-to-step noise slew the tilts at their rate limit
  // (4.7 rad/s after a locked elevator); there the tilts move only for a lasting need.
  std::array<KindWeights, kFlightPhaseCount> change_weight{};
  // After a step that left a moment unmet no change weight is above this cap: the attitude
  // needs every actuator at its rate (wing-borne tilts held by their weight left a locked
  // elevator's pitch unmet for longer: 30 deg of attitude error instead of 18). A force
  // left unmet does not release them: the rate window cuts a force's step noise every
  // other step, and released tilts then chased it at their rate.
  double unmet_moment_change_weight_cap = 1e10;
  double tracking_penalty = 1e8;     // weight of the wrench error against the cost
  std::array<double, 6> axis_priority{{1, 1, 1, 100, 100, 100}};  // Fx Fy Fz Mx My Mz
  double saturation_tolerance = 1e-4;  // normalised residual above which the wrench counts as not achieved
  double surface_trim_rad = 0.0;
  std::array<double, kFlightPhaseCount> thrust_trim_weight_fraction{{0, 1, 0.6, 0.1, 0.6, 1}};
  double lost_rotor_tilt_rad = 0.0;  // the paper drives a lost motor's tilt to zero
  // Weak actuators hold their trim. An actuator that makes little wrench at the operating
  // point has a near-zero column: the tracking term barely constrains it, and a saturated
  // axis (weight gamma p_j) still drives it to a stop. Two such, each with an extra trim
  // weight hold_weight s^2, s in [0, 1] its shortfall:
  //  - a surface whose authority a (the largest normalised wrench of its column over its
  //    range, max_j |Bn_ji|: the airspeed's doing) is below the phase's surface_authority:
  //    s = 1 - a / surface_authority. Rotor-borne the rotors carry the moments and a surface's
  //    share in a gusty hover's 5-7 m/s only swung it; in the transitions it is part of the
  //    blend (on its stop it carries the back-transition's pitch moment at 7 m/s);
  //  - the tilt of an idle rotor, one whose thrust T (at the linearisation) is below
  //    idle_thrust_fraction of the phase's rotor thrust trim T_trim (the partner of a lost
  //    motor in hover): s = 1 - T / (idle_thrust_fraction T_trim). Relative to the trim, as
  //    a cruise tilt at 1-2 N is no idle rotor's. By flight phase: rotor-borne, a rotor the
  //    trim leaves idle is one whose thrust would unbalance the moments; wing-borne, the two
  //    a locked aileron's roll trim leaves idle (their tilts make no wrench, and a saturated
  //    roll freed them); in the transitions an idle rotor's tilt is how it comes back.
  std::array<double, kFlightPhaseCount> surface_authority{};  // by flight phase; 0: off
  double surface_hold_weight = 0.0;
  // The same shortfall on the change from the previous command (change weight +=
  // surface_change_hold_weight s^2): a weak surface the saturation moved moves back slowly.
  // A saturated axis that comes and goes step to step (a gust upsetting the three-rotor
  // hover) otherwise swung it between its trim and a deflection at the control rate.
  double surface_change_hold_weight = 0.0;
  double idle_thrust_fraction = 0.0;  // 0: off
  std::array<double, kFlightPhaseCount> idle_tilt_hold_weight{};
  // By flight phase: after a saturated step, an idle rotor's tilt trim is the tilt at which
  // its thrust would cut the unmet wrench (idle_tilt_aim.hpp), not the schedule.
  std::array<bool, kFlightPhaseCount> idle_tilt_aim{};
  double active_bound_tolerance = 1e-6;  // fraction of an actuator's range
  int active_set_max_iterations = 100;
  // Sequential QP: where the solution's rotor thrusts land farther than
  // `relinearisation_threshold` (a fraction of the thrust range) from the point the problem
  // was linearised about, linearise again about them and solve once more, up to
  // `relinearisation_passes` times per step (0: one linearised solve).
  int relinearisation_passes = 1;
  double relinearisation_threshold = 0.02;
  IpoptSettings ipopt;      // "ipopt" (tuned linearised problem)
  IpoptSettings ipopt_nlp;  // "ipopt_nlp" (exact nonlinear problem)
};

AllocationConfig load_allocation_config(const std::string& path);
AllocationConfig parse_allocation_config(const ConfigNode& root);

// The default file of the repository, relative to the source root.
constexpr const char* kDefaultAllocationFile = "config/allocation/allocation.yaml";

// The settings "ipopt_default" runs with: Ipopt's own defaults, MUMPS, no warm start.
IpoptSettings default_ipopt_settings();

}  // namespace vtol::allocation
