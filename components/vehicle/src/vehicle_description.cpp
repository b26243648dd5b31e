#include "vtol/vehicle/vehicle_description.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace vtol::vehicle {

Eigen::Vector3d RotorDescription::thrust_direction_body(double tilt_rad) {
  return Eigen::Vector3d(std::sin(tilt_rad), 0.0, -std::cos(tilt_rad));
}

namespace {

Eigen::Vector3d unit_vector(const ConfigNode& node, const std::string& key) {
  const Eigen::Vector3d v = node.get_vector3(key);
  if (v.norm() < 1e-9) node.fail(key, "must be a non-zero direction");
  return v.normalized();
}

void check_ordered(const ConfigNode& node, const std::string& lo_key, double lo, double hi) {
  if (!(lo < hi)) node.fail(lo_key, "minimum must be below maximum");
}

// The rotor fields rotor_defaults may give for every rotor.
const std::vector<std::string> kRotorDefaultKeys = {"thrust_coefficient_n_per_radps2", "max_speed_radps",
                                                    "drag_torque_coefficient_m", "time_constant_up_s",
                                                    "time_constant_down_s", "tilt_min_rad", "tilt_max_rad",
                                                    "tilt_rate_limit_radps", "tilt_time_constant_s"};

RotorDescription parse_rotor(const ConfigNode& n, const ConfigNode& defaults) {
  std::vector<std::string> keys = kRotorDefaultKeys;
  keys.insert(keys.end(), {"name", "position_body_m", "spin"});
  n.allow_only(keys);
  // A rotor field may be given per rotor; otherwise it comes from rotor_defaults.
  auto field = [&](const std::string& key) { return n.has(key) ? n : defaults; };
  RotorDescription r;
  r.name = n.get_string("name");
  r.position_body_m = n.get_vector3("position_body_m");
  const std::string spin = n.get_string("spin");
  if (spin == "ccw") {
    r.spin = SpinDirection::kCounterClockwise;
  } else if (spin == "cw") {
    r.spin = SpinDirection::kClockwise;
  } else {
    n.fail("spin", "must be 'ccw' or 'cw', got '" + spin + "'");
  }
  r.thrust_coefficient_n_per_radps2 = field("thrust_coefficient_n_per_radps2").get_positive("thrust_coefficient_n_per_radps2");
  r.max_speed_radps = field("max_speed_radps").get_positive("max_speed_radps");
  r.max_thrust_n = r.thrust_coefficient_n_per_radps2 * r.max_speed_radps * r.max_speed_radps;
  // Each factor finite and positive, the product may still overflow: an infinite actuator
  // limit would reach every consumer of the actuator table.
  if (!std::isfinite(r.max_thrust_n)) {
    field("max_speed_radps").fail("max_speed_radps", "maximum thrust (thrust_coefficient_n_per_radps2 x max_speed_radps^2) is not finite");
  }
  r.drag_torque_coefficient_m = field("drag_torque_coefficient_m").get_double_in("drag_torque_coefficient_m", 0.0, 1.0);
  r.time_constant_up_s = field("time_constant_up_s").get_positive("time_constant_up_s");
  r.time_constant_down_s = field("time_constant_down_s").get_positive("time_constant_down_s");
  r.tilt_min_rad = field("tilt_min_rad").get_double_in("tilt_min_rad", -M_PI, M_PI);
  r.tilt_max_rad = field("tilt_max_rad").get_double_in("tilt_max_rad", -M_PI, M_PI);
  check_ordered(field("tilt_min_rad"), "tilt_min_rad", r.tilt_min_rad, r.tilt_max_rad);
  r.tilt_rate_limit_radps = field("tilt_rate_limit_radps").get_positive("tilt_rate_limit_radps");
  r.tilt_time_constant_s = field("tilt_time_constant_s").get_positive("tilt_time_constant_s");
  return r;
}

SurfaceDescription parse_surface(const ConfigNode& n) {
  n.allow_only({"name", "plate", "area_m2", "centre_of_pressure_body_m", "force_axis_body", "lift_slope_per_rad", "min_rad",
                "max_rad", "rate_limit_radps", "time_constant_s"});
  SurfaceDescription s;
  s.name = n.get_string("name");
  s.plate = n.get_string("plate");
  s.area_m2 = n.get_positive("area_m2");
  s.centre_of_pressure_body_m = n.get_vector3("centre_of_pressure_body_m");
  s.force_axis_body = unit_vector(n, "force_axis_body");
  s.lift_slope_per_rad = n.get_positive("lift_slope_per_rad");
  s.min_rad = n.get_double_in("min_rad", -M_PI / 2, M_PI / 2);
  s.max_rad = n.get_double_in("max_rad", -M_PI / 2, M_PI / 2);
  check_ordered(n, "min_rad", s.min_rad, s.max_rad);
  s.rate_limit_radps = n.get_positive("rate_limit_radps");
  s.time_constant_s = n.get_positive("time_constant_s");
  return s;
}

PlateDescription parse_plate(const ConfigNode& n) {
  n.allow_only({"name", "area_m2", "centre_of_pressure_body_m", "normal_body", "span_axis_body", "lift_slope_per_rad",
                "zero_lift_alpha_rad", "stall_alpha_rad", "post_stall_lift_slope_per_rad", "drag_zero", "induced_drag_factor"});
  PlateDescription p;
  p.name = n.get_string("name");
  p.area_m2 = n.get_positive("area_m2");
  p.centre_of_pressure_body_m = n.get_vector3("centre_of_pressure_body_m");
  p.normal_body = unit_vector(n, "normal_body");
  p.span_axis_body = unit_vector(n, "span_axis_body");
  if (std::abs(p.normal_body.dot(p.span_axis_body)) > 1e-6) n.fail("span_axis_body", "must be perpendicular to normal_body");
  p.lift_slope_per_rad = n.get_positive("lift_slope_per_rad");
  p.zero_lift_alpha_rad = n.get_double_in("zero_lift_alpha_rad", -0.5, 0.5);
  p.stall_alpha_rad = n.get_double_in("stall_alpha_rad", 0.05, 1.0);
  p.post_stall_lift_slope_per_rad = n.get_double("post_stall_lift_slope_per_rad");
  p.drag_zero = n.get_double_in("drag_zero", 0.0, 2.0);
  p.induced_drag_factor = n.get_double_in("induced_drag_factor", 0.0, 2.0);
  return p;
}

Eigen::Matrix3d parse_inertia(const ConfigNode& n) {
  n.allow_only({"xx", "yy", "zz", "xy", "xz", "yz"});
  Eigen::Matrix3d j;
  const double xy = n.get_double_or("xy", 0.0), xz = n.get_double_or("xz", 0.0), yz = n.get_double_or("yz", 0.0);
  j << n.get_positive("xx"), -xy, -xz, -xy, n.get_positive("yy"), -yz, -xz, -yz, n.get_positive("zz");
  // A physical inertia is positive definite and obeys the triangle inequality.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(j);
  if (eig.eigenvalues().minCoeff() <= 0.0) n.fail("inertia is not positive definite");
  const Eigen::Vector3d d = j.diagonal();
  if (d.x() > d.y() + d.z() + 1e-9 || d.y() > d.x() + d.z() + 1e-9 || d.z() > d.x() + d.y() + 1e-9) {
    n.fail("principal moments violate the triangle inequality");
  }
  return j;
}

}  // namespace

VehicleDescription parse_vehicle(const ConfigNode& root) {
  root.allow_only({"name", "mass_kg", "gravity_mps2", "air_density_kgpm3", "inertia_kgm2", "rotor_defaults", "rotors",
                   "surfaces", "aerodynamics", "envelope", "ground"});
  VehicleDescription v;
  v.source_file = root.file();
  v.name = root.get_string("name");
  v.mass_kg = root.get_positive("mass_kg");
  v.gravity_mps2 = root.get_double_in("gravity_mps2", 9.7, 9.9);
  v.air_density_kgpm3 = root.get_double_in("air_density_kgpm3", 0.5, 1.5);
  v.inertia_kgm2 = parse_inertia(root["inertia_kgm2"]);

  const ConfigNode defaults = root["rotor_defaults"];
  if (root.has("rotor_defaults")) defaults.allow_only(kRotorDefaultKeys);
  const ConfigNode rotors = root["rotors"];
  if (!rotors.is_sequence() || rotors.size() == 0) rotors.fail("must be a non-empty list");
  for (std::size_t i = 0; i < rotors.size(); ++i) v.rotors.push_back(parse_rotor(rotors.at(i), defaults));

  const ConfigNode aero = root["aerodynamics"];
  aero.allow_only({"plates", "fuselage_drag_area_m2", "damping_nm_per_radps_per_pa"});
  const ConfigNode plates = aero["plates"];
  if (!plates.is_sequence()) plates.fail("must be a list");
  std::set<std::string> plate_names;
  for (std::size_t i = 0; i < plates.size(); ++i) {
    v.plates.push_back(parse_plate(plates.at(i)));
    if (!plate_names.insert(v.plates.back().name).second) plates.at(i).fail("name", "duplicate plate name");
  }
  v.fuselage_drag_area_m2 = aero.get_double_in("fuselage_drag_area_m2", 0.0, 10.0);
  v.damping_nm_per_radps_per_pa = aero.get_vector3("damping_nm_per_radps_per_pa");

  const ConfigNode surfaces = root["surfaces"];
  if (!surfaces.is_sequence()) surfaces.fail("must be a list");
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    v.surfaces.push_back(parse_surface(surfaces.at(i)));
    if (!plate_names.count(v.surfaces.back().plate)) {
      surfaces.at(i).fail("plate", "names no plate of aerodynamics.plates: '" + v.surfaces.back().plate + "'");
    }
  }

  const ConfigNode env = root["envelope"];
  env.allow_only({"cruise_airspeed_mps", "stall_airspeed_mps", "transition_airspeed_mps", "max_tilt_rate_schedule_radps"});
  v.envelope.cruise_airspeed_mps = env.get_positive("cruise_airspeed_mps");
  v.envelope.stall_airspeed_mps = env.get_positive("stall_airspeed_mps");
  v.envelope.transition_airspeed_mps = env.get_positive("transition_airspeed_mps");
  v.envelope.max_tilt_rate_schedule_radps = env.get_positive("max_tilt_rate_schedule_radps");
  if (v.envelope.stall_airspeed_mps >= v.envelope.cruise_airspeed_mps) env.fail("stall_airspeed_mps", "must be below cruise_airspeed_mps");

  const ConfigNode ground = root["ground"];
  ground.allow_only({"gear_points_body_m", "crash_vertical_speed_mps", "crash_tilt_rad"});
  const ConfigNode gear = ground["gear_points_body_m"];
  if (!gear.is_sequence() || gear.size() < 3) gear.fail("needs at least 3 contact points");
  for (std::size_t i = 0; i < gear.size(); ++i) v.ground.gear_points_body_m.push_back(gear.at(i).as_vector3());
  v.ground.crash_vertical_speed_mps = ground.get_positive("crash_vertical_speed_mps");
  v.ground.crash_tilt_rad = ground.get_double_in("crash_tilt_rad", 0.1, M_PI);

  // Actuator vector: thrusts, tilts, surfaces.
  std::set<std::string> names;
  auto add = [&](ActuatorInfo a, const ConfigNode& where) {
    if (!names.insert(a.name).second) where.fail("name", "duplicate actuator name '" + a.name + "'");
    v.actuators.push_back(std::move(a));
  };
  for (int r = 0; r < v.rotor_count(); ++r) {
    const RotorDescription& rd = v.rotors[r];
    add({"rotor_" + rd.name, ActuatorKind::kRotorThrust, r, 0.0, rd.max_thrust_n, std::numeric_limits<double>::infinity()}, rotors.at(r));
  }
  for (int r = 0; r < v.rotor_count(); ++r) {
    const RotorDescription& rd = v.rotors[r];
    add({"tilt_" + rd.name, ActuatorKind::kTilt, r, rd.tilt_min_rad, rd.tilt_max_rad, rd.tilt_rate_limit_radps}, rotors.at(r));
  }
  for (int s = 0; s < static_cast<int>(v.surfaces.size()); ++s) {
    const SurfaceDescription& sd = v.surfaces[s];
    add({sd.name, ActuatorKind::kSurface, s, sd.min_rad, sd.max_rad, sd.rate_limit_radps}, surfaces.at(s));
  }
  if (v.actuator_count() > 16) root.fail("rotors", "more than 16 actuators (the topic bound MAX_ACTUATORS)");

  // Hover must be possible with margin: all rotors together lift well above the weight.
  double total_thrust_n = 0.0;
  for (const auto& r : v.rotors) total_thrust_n += r.max_thrust_n;
  if (total_thrust_n < 1.5 * v.weight_n()) root.fail("rotors", "total maximum thrust is below 1.5 x weight");
  return v;
}

VehicleDescription load_vehicle(const std::string& path) { return parse_vehicle(ConfigNode::load_file(path)); }

int actuator_named(const ConfigNode& node, const std::string& key, const VehicleDescription& vehicle) {
  const std::string name = node.get_string(key);
  const int index = vehicle.actuator_index(name);
  if (index < 0) node.fail(key, "not an actuator of vehicle '" + vehicle.name + "': '" + name + "'");
  return index;
}

int VehicleDescription::actuator_index(const std::string& actuator_name) const {
  for (int i = 0; i < actuator_count(); ++i) {
    if (actuators[i].name == actuator_name) return i;
  }
  return -1;
}

double VehicleDescription::wing_area_m2() const {
  double area = 0.0;
  for (const auto& p : plates) {
    if (p.name.rfind("wing", 0) == 0) area += p.area_m2;
  }
  return area;
}

}  // namespace vtol::vehicle
