#include "vtol/sim/scenario.hpp"

#include <cmath>

namespace vtol::sim {

namespace {

Eigen::Vector3d vector3_or_zero(const ConfigNode& n, const std::string& key) {
  return n.has(key) ? n.get_vector3(key) : Eigen::Vector3d::Zero();
}

InitialCondition parse_initial(const ConfigNode& n, const vehicle::VehicleDescription& vehicle) {
  n.allow_only({"trim", "on_ground", "position_ned_m", "velocity_ned_mps", "euler_rpy_rad", "angular_velocity_body_radps",
                "airspeed_mps", "actuators"});
  InitialCondition ic;
  const std::string trim = n.get_string_or("trim", "none");
  if (trim == "none") {
    ic.trim = InitialTrim::kNone;
  } else if (trim == "hover") {
    ic.trim = InitialTrim::kHover;
  } else if (trim == "cruise") {
    ic.trim = InitialTrim::kCruise;
  } else {
    n.fail("trim", "must be none, hover or cruise, got '" + trim + "'");
  }
  ic.on_ground = n.get_bool_or("on_ground", false);
  if (!ic.on_ground) ic.position_ned_m = n.get_vector3("position_ned_m");
  if (!ic.on_ground && ic.position_ned_m.z() > 0.0) n.fail("position_ned_m", "starts below the ground (NED z > 0)");
  ic.velocity_ned_mps = vector3_or_zero(n, "velocity_ned_mps");
  ic.euler_rpy_rad = vector3_or_zero(n, "euler_rpy_rad");
  ic.angular_velocity_body_radps = vector3_or_zero(n, "angular_velocity_body_radps");
  if (ic.trim == InitialTrim::kCruise) {
    ic.airspeed_mps = n.has("airspeed_mps") ? n.get_positive("airspeed_mps") : vehicle.envelope.cruise_airspeed_mps;
    if (ic.on_ground) n.fail("on_ground", "a cruise trim cannot start on the ground");
  }
  if (n.has("actuators")) {
    if (ic.trim != InitialTrim::kNone) n.fail("actuators", "only with trim: none (a trim sets the actuators)");
    const ConfigNode a = n["actuators"];
    for (const std::string& name : a.keys()) {
      const int index = vehicle.actuator_index(name);
      if (index < 0) a.fail(name, "not an actuator of vehicle '" + vehicle.name + "'");
      const auto& info = vehicle.actuators[index];
      ic.actuators[index] = a.get_double_in(name, info.min, info.max);
    }
  }
  return ic;
}

WindConfig parse_wind(const ConfigNode& n) {
  n.allow_only({"mean_ned_mps", "turbulence_std_mps", "turbulence_time_constant_s", "gusts"});
  WindConfig w;
  w.mean_ned_mps = vector3_or_zero(n, "mean_ned_mps");
  w.turbulence_std_mps = vector3_or_zero(n, "turbulence_std_mps");
  if (w.turbulence_std_mps.minCoeff() < 0.0) n.fail("turbulence_std_mps", "standard deviations must be >= 0");
  w.turbulence_time_constant_s = n.has("turbulence_time_constant_s") ? n.get_positive("turbulence_time_constant_s") : 1.0;
  if (n.has("gusts")) {
    const ConfigNode gusts = n["gusts"];
    if (!gusts.is_sequence()) gusts.fail("must be a list");
    for (std::size_t i = 0; i < gusts.size(); ++i) {
      const ConfigNode g = gusts.at(i);
      g.allow_only({"start_s", "duration_s", "amplitude_ned_mps"});
      w.gusts.push_back({g.get_double_in("start_s", 0.0, 1e6), g.get_positive("duration_s"), g.get_vector3("amplitude_ned_mps")});
    }
  }
  return w;
}

ActuatorFault parse_fault(const ConfigNode& n, const vehicle::VehicleDescription& vehicle) {
  n.allow_only({"actuator", "kind", "efficiency", "angle_rad", "at_time_s"});
  ActuatorFault f;
  f.actuator = vehicle::actuator_named(n, "actuator", vehicle);
  const std::string kind = n.get_string("kind");
  if (!failure_kind_from_name(kind, f.kind)) n.fail("kind", "must be loss or lock, got '" + kind + "'");
  const std::string value_key = f.kind == FaultKind::kLoss ? "efficiency" : "angle_rad";
  f.value = n.get_double(value_key);
  f.at_time_s = n.get_double_in("at_time_s", 0.0, 1e6);
  const InjectResult check = check_fault(f, vehicle);
  if (check == InjectResult::kKindMismatch) n.fail("kind", describe(check));
  if (check != InjectResult::kAccepted) n.fail(value_key, describe(check));
  return f;
}

}  // namespace

const char* describe(InjectResult r) {
  switch (r) {
    case InjectResult::kAccepted: return "accepted";
    case InjectResult::kUnknownActuator: return "unknown actuator";
    case InjectResult::kKindMismatch: return "a rotor can only lose efficiency (loss), a servo only lock (lock)";
    case InjectResult::kValueOutOfRange: return "value outside the actuator's range (efficiency 0..1, lock angle within travel)";
    case InjectResult::kTooManyFaults: return "too many faults";
  }
  return "invalid";
}

InjectResult check_fault(const ActuatorFault& f, const vehicle::VehicleDescription& vehicle) {
  if (f.actuator < 0 || f.actuator >= vehicle.actuator_count()) return InjectResult::kUnknownActuator;
  if (!std::isfinite(f.value) || !std::isfinite(f.at_time_s)) return InjectResult::kValueOutOfRange;
  const auto& info = vehicle.actuators[f.actuator];
  const bool rotor = info.kind == vehicle::ActuatorKind::kRotorThrust;
  if (f.kind == FaultKind::kLoss) {
    if (!rotor) return InjectResult::kKindMismatch;
    if (f.value < 0.0 || f.value > 1.0) return InjectResult::kValueOutOfRange;
  } else if (f.kind == FaultKind::kLock) {
    if (rotor) return InjectResult::kKindMismatch;
    if (f.value < info.min || f.value > info.max) return InjectResult::kValueOutOfRange;
  } else {
    return InjectResult::kKindMismatch;
  }
  return InjectResult::kAccepted;
}

Scenario parse_scenario(const ConfigNode& root, const vehicle::VehicleDescription& vehicle) {
  root.allow_only({"name", "seed", "duration_s", "initial", "wind", "faults"});
  Scenario s;
  s.source_file = root.file();
  s.name = root.get_string("name");
  const long seed = root.get_int("seed");
  if (seed < 0) root.fail("seed", "must be >= 0");
  s.seed = static_cast<std::uint64_t>(seed);
  s.duration_s = root.get_positive("duration_s");
  s.initial = parse_initial(root["initial"], vehicle);
  if (root.has("wind")) s.wind = parse_wind(root["wind"]);
  if (root.has("faults")) {
    const ConfigNode faults = root["faults"];
    if (!faults.is_sequence()) faults.fail("must be a list");
    for (std::size_t i = 0; i < faults.size(); ++i) s.faults.push_back(parse_fault(faults.at(i), vehicle));
  }
  return s;
}

Scenario load_scenario(const std::string& path, const vehicle::VehicleDescription& vehicle) {
  return parse_scenario(ConfigNode::load_file(path), vehicle);
}

}  // namespace vtol::sim
