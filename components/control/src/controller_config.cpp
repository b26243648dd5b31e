// Reads and checks the controller configuration (see controller_config.hpp).
#include "vtol/control/controller_config.hpp"

#include <cmath>


namespace vtol::control {

double rotors_total_max_thrust_n(const vehicle::VehicleDescription& vehicle) {
  double total_n = 0.0;
  for (const auto& r : vehicle.rotors) total_n += r.max_thrust_n;
  return total_n;
}

namespace {


Eigen::Vector3d positive_vector3(const ConfigNode& node, const std::string& key) {
  const Eigen::Vector3d v = node.get_vector3(key);
  if (!(v.minCoeff() > 0.0)) node.fail(key, "every component must be > 0");
  return v;
}

Eigen::Vector3d non_negative_vector3(const ConfigNode& node, const std::string& key) {
  const Eigen::Vector3d v = node.get_vector3(key);
  if (!(v.minCoeff() >= 0.0)) node.fail(key, "every component must be >= 0");
  return v;
}

AttitudeGains parse_attitude(const ConfigNode& n) {
  n.allow_only({"attitude_gain_per_s", "rate_gain_per_s", "rate_integral_gain_per_s2",
                          "rate_integral_limit_radps2", "max_rate_radps"});
  AttitudeGains g;
  g.attitude_gain_per_s = positive_vector3(n, "attitude_gain_per_s");
  g.rate_gain_per_s = positive_vector3(n, "rate_gain_per_s");
  g.rate_integral_gain_per_s2 = non_negative_vector3(n, "rate_integral_gain_per_s2");
  g.rate_integral_limit_radps2 = non_negative_vector3(n, "rate_integral_limit_radps2");
  g.max_rate_radps = positive_vector3(n, "max_rate_radps");
  return g;
}

MultirotorConfig parse_multirotor(const ConfigNode& n, const vehicle::VehicleDescription& v) {
  n.allow_only({"position_gain_horizontal_per_s", "position_gain_vertical_per_s",
                          "velocity_gain_horizontal_per_s", "velocity_gain_vertical_per_s",
                          "velocity_integral_gain_horizontal_per_s2", "velocity_integral_gain_vertical_per_s2",
                          "velocity_integral_limit_mps2", "max_horizontal_speed_mps", "max_climb_speed_mps",
                          "max_descent_speed_mps", "max_horizontal_accel_mps2", "setpoint_accel_mps2", "feedforward_time_constant_s", "max_up_accel_mps2",
                          "max_down_accel_mps2", "max_tilt_rad", "min_thrust_fraction", "max_thrust_fraction",
                          "hover_accept_speed_mps", "yaw_align_tolerance_rad"});
  MultirotorConfig c;
  c.position_gain_horizontal_per_s = n.get_positive("position_gain_horizontal_per_s");
  c.position_gain_vertical_per_s = n.get_positive("position_gain_vertical_per_s");
  c.velocity_gain_horizontal_per_s = n.get_positive("velocity_gain_horizontal_per_s");
  c.velocity_gain_vertical_per_s = n.get_positive("velocity_gain_vertical_per_s");
  c.velocity_integral_gain_horizontal_per_s2 = n.get_double_in("velocity_integral_gain_horizontal_per_s2", 0.0, 100.0);
  c.velocity_integral_gain_vertical_per_s2 = n.get_double_in("velocity_integral_gain_vertical_per_s2", 0.0, 100.0);
  c.velocity_integral_limit_mps2 = n.get_double_in("velocity_integral_limit_mps2", 0.0, 20.0);
  c.max_horizontal_speed_mps = n.get_positive("max_horizontal_speed_mps");
  c.max_climb_speed_mps = n.get_positive("max_climb_speed_mps");
  c.max_descent_speed_mps = n.get_positive("max_descent_speed_mps");
  c.max_horizontal_accel_mps2 = n.get_positive("max_horizontal_accel_mps2");
  c.setpoint_accel_mps2 = n.get_positive("setpoint_accel_mps2");
  if (c.setpoint_accel_mps2 > c.max_horizontal_accel_mps2) n.fail("setpoint_accel_mps2", "exceeds max_horizontal_accel_mps2");
  c.feedforward_time_constant_s = n.get_double_in("feedforward_time_constant_s", 0.0, 5.0);
  c.max_up_accel_mps2 = n.get_positive("max_up_accel_mps2");
  c.max_down_accel_mps2 = n.get_double_in("max_down_accel_mps2", 0.0, 9.0);
  c.max_tilt_rad = n.get_double_in("max_tilt_rad", 0.05, 1.2);
  c.min_thrust_fraction = n.get_double_in("min_thrust_fraction", 0.0, 0.5);
  c.max_thrust_fraction = n.get_double_in("max_thrust_fraction", 0.1, 1.0);
  if (c.min_thrust_fraction >= c.max_thrust_fraction) n.fail("min_thrust_fraction", "must be below max_thrust_fraction");
  // The thrust band must contain hover and the commanded climb acceleration.
  const double total_n = rotors_total_max_thrust_n(v);
  if (c.min_thrust_fraction * total_n >= v.weight_n()) n.fail("min_thrust_fraction", "minimum thrust would not let the vehicle descend");
  if (c.max_thrust_fraction * total_n < v.mass_kg * (v.gravity_mps2 + c.max_up_accel_mps2)) {
    n.fail("max_thrust_fraction", "maximum thrust cannot hover with max_up_accel_mps2");
  }
  c.hover_accept_speed_mps = n.get_positive("hover_accept_speed_mps");
  c.yaw_align_tolerance_rad = n.get_double_in("yaw_align_tolerance_rad", 0.001, M_PI);
  return c;
}

LandingConfig parse_landing(const ConfigNode& n) {
  n.allow_only({"descent_speed_mps", "touchdown_height_m", "touchdown_vertical_speed_mps", "touchdown_time_s",
                          "max_tilt_rad"});
  LandingConfig c;
  c.descent_speed_mps = n.get_positive("descent_speed_mps");
  c.touchdown_height_m = n.get_positive("touchdown_height_m");
  c.touchdown_vertical_speed_mps = n.get_positive("touchdown_vertical_speed_mps");
  c.touchdown_time_s = n.get_positive("touchdown_time_s");
  c.max_tilt_rad = n.get_double_in("max_tilt_rad", 0.01, 1.2);
  if (c.touchdown_vertical_speed_mps >= c.descent_speed_mps) {
    n.fail("touchdown_vertical_speed_mps", "must be below descent_speed_mps, or descent reads as touchdown");
  }
  return c;
}

TransitionConfig parse_transition(const ConfigNode& n, const vehicle::VehicleDescription& v) {
  n.allow_only({"tilt_schedule_start_airspeed_mps", "tilt_fixed_wing_rad", "tilt_complete_tolerance_rad",
                          "forward_accel_mps2", "decel_mps2", "max_horizontal_accel_mps2", "min_pitch_rad",
                          "max_pitch_rad", "lift_share_gain_per_s", "max_roll_rad", "cross_track_gain_per_s", "max_lateral_speed_mps",
                          "back_transition_end_speed_mps", "crab_zero_airspeed_mps", "crab_full_airspeed_mps",
                          "hover_entry_blend_s"});
  TransitionConfig c;
  c.tilt_schedule_start_airspeed_mps = n.get_double_in("tilt_schedule_start_airspeed_mps", 0.0, 100.0);
  if (c.tilt_schedule_start_airspeed_mps >= v.envelope.transition_airspeed_mps) {
    n.fail("tilt_schedule_start_airspeed_mps", "must be below the vehicle's transition_airspeed_mps");
  }
  c.tilt_fixed_wing_rad = n.get_positive("tilt_fixed_wing_rad");
  for (const auto& r : v.rotors) {
    if (c.tilt_fixed_wing_rad > r.tilt_max_rad) n.fail("tilt_fixed_wing_rad", "beyond the tilt range of rotor " + r.name);
  }
  c.tilt_complete_tolerance_rad = n.get_double_in("tilt_complete_tolerance_rad", 1e-4, 0.3);
  c.forward_accel_mps2 = n.get_positive("forward_accel_mps2");
  c.decel_mps2 = n.get_positive("decel_mps2");
  c.max_horizontal_accel_mps2 = n.get_positive("max_horizontal_accel_mps2");
  if (c.forward_accel_mps2 > c.max_horizontal_accel_mps2) n.fail("forward_accel_mps2", "exceeds max_horizontal_accel_mps2");
  c.min_pitch_rad = n.get_double_in("min_pitch_rad", -0.5, 0.5);
  c.max_pitch_rad = n.get_double_in("max_pitch_rad", -0.5, 0.5);
  if (c.min_pitch_rad > c.max_pitch_rad) n.fail("min_pitch_rad", "must not exceed max_pitch_rad");
  c.lift_share_gain_per_s = n.get_double_in("lift_share_gain_per_s", 0.0, 5.0);
  c.max_roll_rad = n.get_double_in("max_roll_rad", 0.0, 1.0);
  c.cross_track_gain_per_s = n.get_positive("cross_track_gain_per_s");
  c.max_lateral_speed_mps = n.get_positive("max_lateral_speed_mps");
  c.back_transition_end_speed_mps = n.get_positive("back_transition_end_speed_mps");
  c.crab_zero_airspeed_mps = n.get_double_in("crab_zero_airspeed_mps", 0.0, 50.0);
  c.crab_full_airspeed_mps = n.get_double_in("crab_full_airspeed_mps", 0.0, 50.0);
  c.hover_entry_blend_s = n.get_double_in("hover_entry_blend_s", 0.0, 10.0);
  if (c.crab_full_airspeed_mps <= c.crab_zero_airspeed_mps) {
    n.fail("crab_full_airspeed_mps", "must be above crab_zero_airspeed_mps");
  }
  if (c.back_transition_end_speed_mps >= c.tilt_schedule_start_airspeed_mps) {
    n.fail("back_transition_end_speed_mps", "must be below tilt_schedule_start_airspeed_mps (rotors upright at the end)");
  }
  return c;
}

FixedWingConfig parse_fixed_wing(const ConfigNode& n) {
  n.allow_only({"altitude_gain_per_s", "airspeed_gain_per_s", "max_climb_rate_mps", "max_sink_rate_mps",
                          "max_airspeed_rate_mps2", "energy_rate_gain", "energy_rate_integral_gain_per_s",
                          "energy_rate_integral_limit", "balance_rate_gain_rad", "balance_rate_integral_gain_per_s",
                          "balance_rate_integral_limit_rad", "min_pitch_rad", "max_pitch_rad", "max_vertical_accel_mps2",
                          "max_bank_rad", "max_thrust_fraction", "l1_period_s", "l1_damping", "side_force_time_constant_s",
                          "max_side_force_compensation_mps2"});
  FixedWingConfig c;
  c.altitude_gain_per_s = n.get_positive("altitude_gain_per_s");
  c.airspeed_gain_per_s = n.get_positive("airspeed_gain_per_s");
  c.max_climb_rate_mps = n.get_positive("max_climb_rate_mps");
  c.max_sink_rate_mps = n.get_positive("max_sink_rate_mps");
  c.max_airspeed_rate_mps2 = n.get_positive("max_airspeed_rate_mps2");
  c.energy_rate_gain = n.get_double_in("energy_rate_gain", 0.0, 0.9);  // algebraic loop: < 1
  c.energy_rate_integral_gain_per_s = n.get_double_in("energy_rate_integral_gain_per_s", 0.0, 20.0);
  c.energy_rate_integral_limit = n.get_double_in("energy_rate_integral_limit", 0.0, 2.0);
  c.balance_rate_gain_rad = n.get_double_in("balance_rate_gain_rad", 0.0, 5.0);
  c.balance_rate_integral_gain_per_s = n.get_double_in("balance_rate_integral_gain_per_s", 0.0, 20.0);
  c.balance_rate_integral_limit_rad = n.get_double_in("balance_rate_integral_limit_rad", 0.0, 1.0);
  c.min_pitch_rad = n.get_double_in("min_pitch_rad", -1.0, 0.0);
  c.max_pitch_rad = n.get_double_in("max_pitch_rad", 0.0, 1.0);
  c.max_vertical_accel_mps2 = n.get_double_in("max_vertical_accel_mps2", 0.1, 50.0);
  c.max_bank_rad = n.get_double_in("max_bank_rad", 0.05, 1.2);
  c.max_thrust_fraction = n.get_double_in("max_thrust_fraction", 0.05, 1.0);
  c.l1_period_s = n.get_positive("l1_period_s");
  c.l1_damping = n.get_double_in("l1_damping", 0.3, 1.5);
  c.side_force_time_constant_s = n.get_double_in("side_force_time_constant_s", 0.0, 10.0);
  c.max_side_force_compensation_mps2 = n.get_double_in("max_side_force_compensation_mps2", 0.0, 10.0);
  return c;
}

AeroEstimateConfig parse_aero_estimate(const ConfigNode& n) {
  n.allow_only({"min_airspeed_mps", "full_airspeed_mps"});
  AeroEstimateConfig c;
  c.min_airspeed_mps = n.get_double_in("min_airspeed_mps", 0.0, 50.0);
  c.full_airspeed_mps = n.get_positive("full_airspeed_mps");
  if (c.full_airspeed_mps <= c.min_airspeed_mps) n.fail("full_airspeed_mps", "must exceed min_airspeed_mps");
  return c;
}

WindEstimateConfig parse_wind(const ConfigNode& n) {
  n.allow_only({"time_constant_s", "min_airspeed_mps"});
  WindEstimateConfig c;
  c.time_constant_s = n.get_double_in("time_constant_s", 0.0, 120.0);
  c.min_airspeed_mps = n.get_double_in("min_airspeed_mps", 0.0, 50.0);
  return c;
}

NavigationConfig parse_navigation(const ConfigNode& n) {
  n.allow_only({"position_time_constant_s", "velocity_time_constant_s", "acceleration_time_constant_s",
                          "airspeed_time_constant_s"});
  NavigationConfig c;
  c.acceleration_time_constant_s = n.get_double_in("acceleration_time_constant_s", 0.0, 5.0);
  c.airspeed_time_constant_s = n.get_double_in("airspeed_time_constant_s", 0.0, 5.0);
  c.position_time_constant_s = n.get_double_in("position_time_constant_s", 0.0, 30.0);
  c.velocity_time_constant_s = n.get_double_in("velocity_time_constant_s", 0.0, 30.0);
  return c;
}

}  // namespace

ControllerConfig parse_controller_config(const ConfigNode& root, const vehicle::VehicleDescription& vehicle) {
  root.allow_only({"dt_s", "max_sample_gap_s", "quaternion_norm_tolerance", "max_moment_body_nm", "moment_saturation_tolerance_nm", "attitude_multirotor",
                             "attitude_fixed_wing", "multirotor", "landing", "transition", "fixed_wing",
                             "aero_estimate", "navigation", "attitude_estimate", "latency_compensation", "wind"});
  ControllerConfig c;
  c.source_file = root.file();
  c.dt_s = root.get_double_in("dt_s", 1e-4, 0.1);
  c.max_sample_gap_s = root.get_double_in("max_sample_gap_s", c.dt_s, 1.0);
  c.quaternion_norm_tolerance = root.get_double_in("quaternion_norm_tolerance", 1e-6, 0.5);
  c.max_moment_body_nm = positive_vector3(root, "max_moment_body_nm");
  c.moment_saturation_tolerance_nm = root.get_positive("moment_saturation_tolerance_nm");
  c.attitude_multirotor = parse_attitude(root["attitude_multirotor"]);
  c.attitude_fixed_wing = parse_attitude(root["attitude_fixed_wing"]);
  c.multirotor = parse_multirotor(root["multirotor"], vehicle);
  c.landing = parse_landing(root["landing"]);
  c.transition = parse_transition(root["transition"], vehicle);
  c.fixed_wing = parse_fixed_wing(root["fixed_wing"]);
  c.aero_estimate = parse_aero_estimate(root["aero_estimate"]);
  c.navigation = parse_navigation(root["navigation"]);
  const ConfigNode latency = root["latency_compensation"];
  latency.allow_only({"max_steps", "disturbance_time_constant_s"});
  c.latency_compensation.max_steps = static_cast<int>(latency.get_int_in("max_steps", 0, 250));
  c.latency_compensation.disturbance_time_constant_s = latency.get_double_in("disturbance_time_constant_s", 0.0, 10.0);
  const ConfigNode attitude_estimate = root["attitude_estimate"];
  attitude_estimate.allow_only({"time_constant_s"});
  c.attitude_time_constant_s = attitude_estimate.get_double_in("time_constant_s", 0.0, 5.0);
  c.wind = parse_wind(root["wind"]);
  return c;
}

ControllerConfig load_controller_config(const std::string& path, const vehicle::VehicleDescription& vehicle) {
  return parse_controller_config(ConfigNode::load_file(path), vehicle);
}

}  // namespace vtol::control
