// Fixed-wing phase law (see wing_borne_law.hpp).
#include "vtol/control/wing_borne_law.hpp"

#include <algorithm>
#include <cmath>

#include "vtol/common/low_pass.hpp"
#include "vtol/control/l1_guidance.hpp"
#include "vtol/control/rotation.hpp"

namespace vtol::control {

WingBorneLaw::WingBorneLaw(const ControllerConfig& config, const vehicle::VehicleDescription& vehicle,
                           const AirframeAeroEstimate& aero)
    : config_(config.fixed_wing),
      aero_(aero),
      mass_kg_(vehicle.mass_kg),
      gravity_mps2_(vehicle.gravity_mps2),
      energy_(config.fixed_wing, vehicle.mass_kg, vehicle.gravity_mps2,
              config.fixed_wing.max_thrust_fraction * rotors_total_max_thrust_n(vehicle)) {}

EnergyInputs WingBorneLaw::energy_inputs(const FlightState& s, const MissionTarget& target, double bank_rad) const {
  EnergyInputs in;
  in.altitude_setpoint_m = -target.position_ned_m.z();
  in.altitude_m = -s.position_ned_m.z();
  in.climb_rate_mps = -s.velocity_ned_mps.z();
  in.airspeed_setpoint_mps = target.airspeed_mps;
  in.airspeed_mps = s.airspeed_mps;
  const double speed = s.velocity_ned_mps.norm();
  const Eigen::Vector3d flight_dir_ned = speed > 1.0 ? Eigen::Vector3d(s.velocity_ned_mps / speed) : s.body_to_ned.col(0);
  in.airspeed_rate_mps2 = s.accel_ned_mps2.dot(flight_dir_ned);
  in.drag_n = -(s.body_to_ned * s.aero.force_body_n).dot(flight_dir_ned);
  in.trim_alpha_rad = aero_.trim_alpha_rad(mass_kg_ * gravity_mps2_ / std::cos(bank_rad), s.airspeed_mps);
  return in;
}

// The side specific force the accelerometer feels (body y, gravity removed): zero in a
// coordinated turn; a stuck rudder's fin load or sideslip in a crosswind shows here.
double WingBorneLaw::side_specific_force_mps2(const FlightState& s) const {
  return (s.body_to_ned.transpose() * (s.accel_ned_mps2 - Eigen::Vector3d(0.0, 0.0, gravity_mps2_))).y();
}

void WingBorneLaw::engage(const FlightState& s, const MissionTarget& target, double thrust_n) {
  reference_airspeed_mps_ = s.airspeed_mps;
  side_force_mps2_ = side_specific_force_mps2(s);
  energy_.engage(energy_inputs(s, target, s.euler_rpy_rad.x()), thrust_n, s.euler_rpy_rad.y());
}

void WingBorneLaw::integrals_into(ControllerMemory& integrals) const {
  integrals.energy_rate = energy_.energy_integral();
  integrals.balance_rad = energy_.balance_integral_rad();
  integrals.side_force_mps2 = side_force_mps2_.value_or(0.0);
}

void WingBorneLaw::restore(const ControllerMemory& integrals) {
  energy_.set_integrals(integrals.energy_rate, integrals.balance_rad);
  side_force_mps2_ = integrals.side_force_mps2;
}

PhaseCommand WingBorneLaw::update(const FlightState& s, const MissionTarget& target, double dt_s) {
  PhaseCommand out;
  const LateralGuidance lateral = l1_lateral_guidance(config_, target.line_start_ned_m, target.position_ned_m,
                                                      s.position_ned_m, s.velocity_ned_mps);
  // A steady side force F_y moves the vehicle sideways by F_y / m whatever the bank, and L1
  // (no integrator) would leave the line by that over its gain: the bank cancels it instead,
  // g tan(bank) = a_lat - F_y / m (small bank), so the lift's share makes up the rest.
  double side_compensation = 0.0;
  if (config_.side_force_time_constant_s > 0.0) {
    const double measured = side_specific_force_mps2(s);
    if (!side_force_mps2_) side_force_mps2_ = measured;
    *side_force_mps2_ += low_pass_gain(config_.side_force_time_constant_s, dt_s) * (measured - *side_force_mps2_);
    side_compensation =
        std::clamp(*side_force_mps2_, -config_.max_side_force_compensation_mps2, config_.max_side_force_compensation_mps2);
  }
  const double bank = std::clamp(std::atan2(lateral.lateral_accel_mps2 - side_compensation, gravity_mps2_),
                                 -config_.max_bank_rad, config_.max_bank_rad);
  const EnergyCommand energy = energy_.update(energy_inputs(s, target, bank), dt_s);

  // Heading along the air-relative course (a crab into the estimated wind); the velocity
  // setpoint along the ground course. The turn's yaw rate in body axes as feedforward, the
  // lateral acceleration the bank and the side force make over the airspeed (Euler
  // kinematics with roll and pitch rates zero).
  const double course = s.ground_course_rad(s.yaw_rad());
  const double heading = s.air_course_rad(course);
  const double yaw_rate = (gravity_mps2_ * std::tan(bank) + side_compensation) / std::max(s.airspeed_mps, 1.0);
  const double roll = s.euler_rpy_rad.x(), pitch = s.euler_rpy_rad.y();
  if (!reference_airspeed_mps_) reference_airspeed_mps_ = s.airspeed_mps;
  const double max_step = config_.max_airspeed_rate_mps2 * dt_s;
  *reference_airspeed_mps_ += std::clamp(target.airspeed_mps - *reference_airspeed_mps_, -max_step, max_step);
  const double reference_airspeed = *reference_airspeed_mps_;
  out.rate_feedforward_body_radps =
      yaw_rate * Eigen::Vector3d(-std::sin(pitch), std::sin(roll) * std::cos(pitch), std::cos(roll) * std::cos(pitch));
  out.attitude_setpoint = quaternion_from_euler_rpy(Eigen::Vector3d(bank, energy.pitch_setpoint_rad, heading));

  out.force_body_n = Eigen::Vector3d(energy.thrust_n, 0.0, 0.0);
  out.position_setpoint_ned_m = target.position_ned_m;
  out.velocity_setpoint_ned_mps = Eigen::Vector3d(reference_airspeed * std::cos(course),
                                                  reference_airspeed * std::sin(course), -energy.climb_rate_setpoint_mps);
  out.airspeed_setpoint_mps = reference_airspeed;
  out.altitude_setpoint_m = -target.position_ned_m.z();
  return out;
}

}  // namespace vtol::control
