// Gains, limits and envelopes of the flight controller, read from config/control/*.yaml.
//
// Every number the control laws use comes from here or from the vehicle description (mass,
// inertia, rotor limits, aerodynamic plates, envelope airspeeds). parse_controller_config
// checks ranges and cross-checks against the vehicle (e.g. the fixed-wing tilt must lie
// within the rotors' tilt range), failing with a ConfigError naming file, line and field.
// It knows nothing of missions (mission.hpp) or of how a node is wired.
#pragma once

#include <Eigen/Core>
#include <string>

#include "vtol/control/latency_predictor.hpp"

#include "vtol/common/config.hpp"
#include "vtol/control/navigation_filter.hpp"
#include "vtol/control/wind_estimate.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::control {

// Quaternion attitude loop and body-rate PI loop, per body axis (roll, pitch, yaw).
struct AttitudeGains {
  Eigen::Vector3d attitude_gain_per_s;          // rate setpoint per rad of attitude error
  Eigen::Vector3d rate_gain_per_s;              // angular acceleration per rad/s of rate error
  Eigen::Vector3d rate_integral_gain_per_s2;
  Eigen::Vector3d rate_integral_limit_radps2;   // clamp of the integral (angular acceleration)
  Eigen::Vector3d max_rate_radps;               // saturation of the rate setpoint
};

// Position -> velocity -> acceleration loops of the rotor-borne phases.
struct MultirotorConfig {
  double position_gain_horizontal_per_s;
  double position_gain_vertical_per_s;
  double velocity_gain_horizontal_per_s;
  double velocity_gain_vertical_per_s;
  double velocity_integral_gain_horizontal_per_s2;
  double velocity_integral_gain_vertical_per_s2;
  double velocity_integral_limit_mps2;
  double max_horizontal_speed_mps;
  double max_climb_speed_mps;
  double max_descent_speed_mps;
  double max_horizontal_accel_mps2;
  double setpoint_accel_mps2;            // approach profile: v <= sqrt(2 a d) to the setpoint
  double feedforward_time_constant_s;   // low-pass of the setpoint's acceleration feedforward
  double max_up_accel_mps2;
  double max_down_accel_mps2;
  double max_tilt_rad;                  // body tilt from level for lateral acceleration
  double min_thrust_fraction;           // of the rotors' total maximum thrust
  double max_thrust_fraction;
  double hover_accept_speed_mps;        // a hover waypoint counts as reached below this speed
  double yaw_align_tolerance_rad;       // heading error allowed before a transition starts
};

struct LandingConfig {
  double descent_speed_mps;
  double touchdown_height_m;            // touchdown is declared only this close above the
                                        // landing waypoint's height
  double touchdown_vertical_speed_mps;  // ... with the descent stopped below this speed
  double touchdown_time_s;              // ... for this long
  double max_tilt_rad;                  // body tilt limit while descending to land
};

// Forward and back transition: tilt schedule against airspeed, along-track acceleration.
struct TransitionConfig {
  double tilt_schedule_start_airspeed_mps;  // tilt trim 0 below; tilt_fixed_wing_rad at the
                                            // envelope's transition airspeed
  double tilt_fixed_wing_rad;
  double tilt_complete_tolerance_rad;
  double forward_accel_mps2;
  double decel_mps2;
  double max_horizontal_accel_mps2;
  double min_pitch_rad;                     // body pitch follows the wing's trim angle of
  double max_pitch_rad;                     // attack, clamped to this band
  double lift_share_gain_per_s;             // forward transition: extra pitch (rad/s) per unit
                                            // of weight the rotors still carry
  double max_roll_rad;
  double cross_track_gain_per_s;
  double max_lateral_speed_mps;
  double back_transition_end_speed_mps;
  // The nose on the line turned by the crab into the estimated wind, in full above
  // crab_full_airspeed_mps, faded out to none at crab_zero_airspeed_mps (the rotor-borne
  // phases hold the line's heading).
  double crab_zero_airspeed_mps;
  double crab_full_airspeed_mps;
  // The attitude setpoint at the end of the back-transition (the wing trim's pitch) blends
  // into the multirotor law's over this time instead of stepping to it (0: step).
  double hover_entry_blend_s;
};

// Total-energy speed/height control and L1 lateral guidance of the wing-borne phase.
struct FixedWingConfig {
  double altitude_gain_per_s;
  double airspeed_gain_per_s;
  double max_climb_rate_mps;
  double max_sink_rate_mps;
  double max_airspeed_rate_mps2;
  double energy_rate_gain;                  // thrust / (m g) per unit of energy-rate error
  double energy_rate_integral_gain_per_s;
  double energy_rate_integral_limit;
  double balance_rate_gain_rad;             // pitch per unit of energy-balance-rate error
  double balance_rate_integral_gain_per_s;
  double balance_rate_integral_limit_rad;
  double min_pitch_rad;
  double max_pitch_rad;
  // The pitch setpoint moves at most this over the airspeed (rad/s): the normal acceleration
  // a change of flight path at constant angle of attack asks for.
  double max_vertical_accel_mps2;
  double max_bank_rad;
  double max_thrust_fraction;               // of the rotors' total maximum thrust
  double l1_period_s;
  double l1_damping;
  // Side-force compensation: the bank also cancels the measured side specific force (a stuck
  // rudder, sideslip in a crosswind), low-passed with this time constant; 0 turns it off.
  double side_force_time_constant_s;
  double max_side_force_compensation_mps2;
};

// Airframe aerodynamic wrench estimate; faded in between these airspeeds, where the flow
// direction and the plate model become meaningful.
struct AeroEstimateConfig {
  double min_airspeed_mps;
  double full_airspeed_mps;
};

struct ControllerConfig {
  std::string source_file;
  double dt_s;
  double max_sample_gap_s;                  // a longer gap since the last taken sample is stepped as this
  double quaternion_norm_tolerance;         // input check: |q| within 1 +- this
  Eigen::Vector3d max_moment_body_nm;       // saturation of the commanded moment
  double moment_saturation_tolerance_nm;    // unallocated moment that freezes a rate integral
  AttitudeGains attitude_multirotor;        // multirotor, landing and transitions
  AttitudeGains attitude_fixed_wing;
  MultirotorConfig multirotor;
  LandingConfig landing;
  TransitionConfig transition;
  FixedWingConfig fixed_wing;
  AeroEstimateConfig aero_estimate;
  NavigationConfig navigation;              // GNSS/accelerometer position and velocity filter
  LatencyCompensationConfig latency_compensation;  // the attitude loops' prediction over commands in flight
  double attitude_time_constant_s = 0.0;    // gyro/attitude complementary filter (attitude_filter.hpp)
  WindEstimateConfig wind;                  // horizontal wind, for the heading into it
};

ControllerConfig parse_controller_config(const ConfigNode& root, const vehicle::VehicleDescription& vehicle);
ControllerConfig load_controller_config(const std::string& path, const vehicle::VehicleDescription& vehicle);

// Sum of the rotors' maximum thrusts: the thrust fractions above refer to it.
double rotors_total_max_thrust_n(const vehicle::VehicleDescription& vehicle);

// The default controller file of the repository, relative to the source root.
constexpr const char* kDefaultControllerFile = "config/control/tiltrotor.yaml";

}  // namespace vtol::control
