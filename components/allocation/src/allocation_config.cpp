// Reads AllocationConfig from YAML (see allocation_config.hpp and config/allocation/).
#include "vtol/allocation/allocation_config.hpp"

#include <cstdlib>

namespace vtol::allocation {

namespace {

SolverKind parse_solver(const ConfigNode& root) {
  const std::string name = root.get_string("solver");
  for (SolverKind kind : {SolverKind::kIpopt, SolverKind::kIpoptDefault, SolverKind::kIpoptNlp, SolverKind::kActiveSet,
                          SolverKind::kPseudoInverse, SolverKind::kLeastNorm}) {
    if (name == solver_name(kind)) return kind;
  }
  root.fail("solver", "unknown solver '" + name + "' (ipopt, ipopt_default, ipopt_nlp, active_set, pinv, least_norm)");
}

KindWeights parse_weights(const ConfigNode& n) {
  n.allow_only({"rotor_thrust", "tilt", "surface"});
  KindWeights w;
  w.rotor_thrust = n.get_positive("rotor_thrust");
  w.tilt = n.get_positive("tilt");
  w.surface = n.get_positive("surface");
  return w;
}

std::vector<IpoptOption> parse_ipopt_options(const ConfigNode& n) {
  std::vector<IpoptOption> options;
  if (!n.is_map()) n.fail("must be a map of Ipopt option names to values");
  for (const std::string& key : n.keys()) {
    const ConfigNode value = n[key];
    IpoptOption o;
    o.name = key;
    const std::string text = value.as_string();
    // Ipopt types its options: integers and numbers must be passed as such.
    char* end = nullptr;
    const long as_long = std::strtol(text.c_str(), &end, 10);
    if (!text.empty() && *end == '\0') {
      o.type = IpoptOption::Type::kInteger;
      o.integer_value = as_long;
    } else {
      const double as_double = std::strtod(text.c_str(), &end);
      if (!text.empty() && *end == '\0') {
        o.type = IpoptOption::Type::kNumber;
        o.number_value = as_double;
      } else {
        o.type = IpoptOption::Type::kString;
        o.string_value = text;
      }
    }
    options.push_back(o);
  }
  return options;
}

IpoptRelinearisedStart parse_relinearised_start(const ConfigNode& n) {
  n.allow_only({"mu_init", "warm_start_bound_push", "warm_start_mult_bound_push"});
  IpoptRelinearisedStart s;
  s.mu_init = n.get_double_in("mu_init", 1e-12, 1.0);
  s.warm_start_bound_push = n.get_double_in("warm_start_bound_push", 1e-12, 0.5);
  s.warm_start_mult_bound_push = n.get_double_in("warm_start_mult_bound_push", 1e-12, 0.5);
  return s;
}

// `linearised`: the section of the linearised problem, which the allocator re-linearises
// (it has relinearised_start; the exact formulation's section has not).
IpoptSettings parse_ipopt(const ConfigNode& n, bool linearised) {
  std::vector<std::string> fields{"linear_solver", "tol", "max_iter", "warm_start", "mehrotra", "mu_strategy",
                                  "mu_init", "warm_start_bound_push", "warm_start_mult_bound_push", "options"};
  if (linearised) fields.push_back("relinearised_start");
  n.allow_only(fields);
  IpoptSettings s;
  s.source_file = n.file();
  s.section = n.path();
  s.linear_solver = n.get_string("linear_solver");
  if (s.linear_solver != "dense_ldl" && s.linear_solver != "mumps") {
    n.fail("linear_solver", "must be 'dense_ldl' or 'mumps', got '" + s.linear_solver + "'");
  }
  s.tuned = true;
  s.tol = n.get_double_in("tol", 1e-14, 1e-2);
  s.max_iter = static_cast<int>(n.get_int_in("max_iter", 1, 10000));
  s.warm_start = n.get_bool("warm_start");
  s.mehrotra = n.get_bool("mehrotra");
  s.mu_strategy = n.get_string("mu_strategy");
  if (s.mu_strategy != "monotone" && s.mu_strategy != "adaptive") n.fail("mu_strategy", "must be 'monotone' or 'adaptive'");
  s.mu_init = n.get_double_in("mu_init", 1e-12, 1.0);
  s.warm_start_bound_push = n.get_double_in("warm_start_bound_push", 1e-12, 0.5);
  s.warm_start_mult_bound_push = n.get_double_in("warm_start_mult_bound_push", 1e-12, 0.5);
  if (linearised) s.relinearised = parse_relinearised_start(n["relinearised_start"]);
  if (n.has("options")) s.options = parse_ipopt_options(n["options"]);
  return s;
}

const char* kPhaseKeys[kFlightPhaseCount] = {"ground",     "multirotor",       "transition_to_fw",
                                             "fixed_wing", "transition_to_mc", "landing"};

// Each weight is one number for every flight phase or a map by phase.
std::array<KindWeights, kFlightPhaseCount> parse_phase_weights(const ConfigNode& n) {
  n.allow_only({"rotor_thrust", "tilt", "surface"});
  std::array<KindWeights, kFlightPhaseCount> w;
  const auto read = [&](const char* key, double KindWeights::*field) {
    const ConfigNode by_phase = n[key];
    if (by_phase.is_map()) by_phase.allow_only(std::vector<std::string>(kPhaseKeys, kPhaseKeys + kFlightPhaseCount));
    for (int p = 0; p < kFlightPhaseCount; ++p)
      w[p].*field = by_phase.is_map() ? by_phase.get_positive(kPhaseKeys[p]) : n.get_positive(key);
  };
  read("rotor_thrust", &KindWeights::rotor_thrust);
  read("tilt", &KindWeights::tilt);
  read("surface", &KindWeights::surface);
  return w;
}

}  // namespace

const char* solver_name(SolverKind kind) {
  switch (kind) {
    case SolverKind::kIpopt: return "ipopt";
    case SolverKind::kIpoptDefault: return "ipopt_default";
    case SolverKind::kIpoptNlp: return "ipopt_nlp";
    case SolverKind::kActiveSet: return "active_set";
    case SolverKind::kPseudoInverse: return "pinv";
    case SolverKind::kLeastNorm: return "least_norm";
  }
  return "unknown";
}

IpoptSettings default_ipopt_settings() {
  IpoptSettings s;
  s.section = "ipopt_default";
  s.linear_solver = "mumps";
  s.tuned = false;
  s.warm_start = false;
  s.mehrotra = false;
  return s;
}

AllocationConfig parse_allocation_config(const ConfigNode& root) {
  root.allow_only({"solver", "control_period_s", "airspeed_time_constant_s", "solve_budget_us", "cost", "tracking", "trim", "faults", "weak_actuators",
                   "relinearisation", "active_bound_tolerance", "active_set_max_iterations", "ipopt", "ipopt_nlp"});
  AllocationConfig c;
  c.source_file = root.file();
  c.solver = parse_solver(root);
  c.control_period_s = root.get_double_in("control_period_s", 1e-4, 0.1);
  c.airspeed_time_constant_s = root.get_double_in("airspeed_time_constant_s", 0.0, 5.0);
  c.solve_budget_us = root.get_double_in("solve_budget_us", 1.0, 1e6);

  const ConfigNode cost = root["cost"];
  cost.allow_only({"trim_weight", "change_weight", "unmet_moment_change_weight_cap"});
  c.trim_weight = parse_weights(cost["trim_weight"]);
  c.change_weight = parse_phase_weights(cost["change_weight"]);
  c.unmet_moment_change_weight_cap = cost.get_positive("unmet_moment_change_weight_cap");

  const ConfigNode tracking = root["tracking"];
  tracking.allow_only({"penalty", "axis_priority", "saturation_tolerance"});
  c.tracking_penalty = tracking.get_double_in("penalty", 1.0, 1e12);
  const std::vector<double> priority = tracking["axis_priority"].as_doubles();
  if (priority.size() != 6) tracking.fail("axis_priority", "needs 6 weights: Fx Fy Fz Mx My Mz");
  for (int j = 0; j < 6; ++j) {
    if (!(priority[j] > 0.0)) tracking.fail("axis_priority", "weights must be positive");
    c.axis_priority[j] = priority[j];
  }
  c.saturation_tolerance = tracking.get_double_in("saturation_tolerance", 1e-12, 1.0);

  const ConfigNode trim = root["trim"];
  trim.allow_only({"surface_rad", "thrust_weight_fraction"});
  c.surface_trim_rad = trim.get_double_in("surface_rad", -0.5, 0.5);
  const ConfigNode fractions = trim["thrust_weight_fraction"];
  for (int p = 0; p < kFlightPhaseCount; ++p) c.thrust_trim_weight_fraction[p] = fractions.get_double_in(kPhaseKeys[p], 0.0, 2.0);

  const ConfigNode faults = root["faults"];
  faults.allow_only({"lost_rotor_tilt_rad"});
  c.lost_rotor_tilt_rad = faults.get_double_in("lost_rotor_tilt_rad", -M_PI, M_PI);

  const ConfigNode weak = root["weak_actuators"];
  weak.allow_only({"surface_authority", "surface_hold_weight", "surface_change_hold_weight", "idle_thrust_fraction",
                   "idle_tilt_hold_weight", "idle_tilt_aim"});
  const ConfigNode authority = weak["surface_authority"];
  for (int p = 0; p < kFlightPhaseCount; ++p) c.surface_authority[p] = authority.get_double_in(kPhaseKeys[p], 0.0, 10.0);
  c.surface_hold_weight = weak.get_double_in("surface_hold_weight", 0.0, 1e10);
  c.surface_change_hold_weight = weak.get_double_in("surface_change_hold_weight", 0.0, 1e10);
  c.idle_thrust_fraction = weak.get_double_in("idle_thrust_fraction", 0.0, 1.0);
  const ConfigNode idle_hold = weak["idle_tilt_hold_weight"];
  for (int p = 0; p < kFlightPhaseCount; ++p) c.idle_tilt_hold_weight[p] = idle_hold.get_double_in(kPhaseKeys[p], 0.0, 1e10);
  const ConfigNode idle_aim = weak["idle_tilt_aim"];
  for (int p = 0; p < kFlightPhaseCount; ++p) c.idle_tilt_aim[p] = idle_aim.get_bool(kPhaseKeys[p]);

  c.active_bound_tolerance = root.get_double_in("active_bound_tolerance", 0.0, 0.1);
  c.active_set_max_iterations = static_cast<int>(root.get_int_in("active_set_max_iterations", 1, 10000));
  const ConfigNode relinearisation = root["relinearisation"];
  relinearisation.allow_only({"max_passes", "threshold"});
  c.relinearisation_passes = static_cast<int>(relinearisation.get_int_in("max_passes", 0, 5));
  c.relinearisation_threshold = relinearisation.get_double_in("threshold", 0.0, 1.0);
  c.ipopt = parse_ipopt(root["ipopt"], true);
  c.ipopt_nlp = parse_ipopt(root["ipopt_nlp"], false);
  return c;
}

AllocationConfig load_allocation_config(const std::string& path) {
  return parse_allocation_config(ConfigNode::load_file(path));
}

}  // namespace vtol::allocation
