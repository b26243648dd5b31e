// Measured minus explained body wrench (see wrench_residual.hpp).
#include "vtol/identification/wrench_residual.hpp"

#include <cmath>
#include <string>

#include "vtol/control/air_velocity.hpp"

namespace vtol::identification {

WrenchResidual::WrenchResidual(const vehicle::VehicleDescription& vehicle, const vehicle::EffectivenessModel& model,
                               const ResidualConfig& config, const std::string& source_file, double dt_s)
    : model_(model),
      aero_(vehicle, control::AeroEstimateConfig{config.aero_fade_start_mps, config.aero_fade_full_mps}),
      mass_kg_(vehicle.mass_kg),
      inertia_kgm2_(vehicle.inertia_kgm2),
      dt_s_(dt_s) {
  window_ = static_cast<int>(std::lround(config.window_s / dt_s));
  if (window_ < 1 || window_ > kMaxWindowSteps) {
    throw ConfigError(source_file, 0, config.block + ".window_s",
                      "gives " + std::to_string(window_) + " control steps; 1.." + std::to_string(kMaxWindowSteps) + " allowed");
  }
}

void WrenchResidual::reset() {
  filled_ = 0;
  head_ = 0;
  sum_.setZero();
  state_sum_.setZero();
}

namespace {
double airspeed_mps(const sensing::SensorSample& s) { return s.airspeed_valid ? s.airspeed_mps : s.velocity_ned_mps.norm(); }
// The body's velocity through the air as the estimate takes it: the controller's
// (control/air_velocity.hpp), its horizontal direction from the GNSS velocity less the
// learned horizontal wind.
Eigen::Vector3d velocity_body_mps(const sensing::SensorSample& s, const Eigen::Vector2d& wind_ne_mps) {
  const Eigen::Vector3d ground_less_wind_ned_mps = s.velocity_ned_mps - Eigen::Vector3d(wind_ne_mps.x(), wind_ne_mps.y(), 0.0);
  const Eigen::Matrix3d body_to_ned = s.attitude_body_to_ned.toRotationMatrix();
  return body_to_ned.transpose() * control::air_velocity_ned_mps(ground_less_wind_ned_mps, body_to_ned.col(0), airspeed_mps(s));
}
}  // namespace

WindColumns WrenchResidual::wind_columns(const sensing::SensorSample& s, const Eigen::Vector2d& wind_ne_mps) const {
  // 0.5 m/s: small beside cruise speed (the estimate is linear there, 1.6 deg of flow), large
  // beside the GNSS velocity's noise.
  constexpr double kStepMps = 0.5;
  const Eigen::Vector3d v = velocity_body_mps(s, wind_ne_mps);
  const double airspeed = airspeed_mps(s);
  WindColumns columns;
  for (int axis = 0; axis < 2; ++axis) {
    const Eigen::Vector3d dv = kStepMps * Eigen::Vector3d::Unit(axis + 1);
    // An unseen wind w changes the air velocity by -w.
    const control::AeroWrench ahead = aero_.estimate(v - dv, airspeed, s.gyro_body_radps);
    const control::AeroWrench behind = aero_.estimate(v + dv, airspeed, s.gyro_body_radps);
    columns.col(axis) << (ahead.force_body_n - behind.force_body_n) / (2.0 * kStepMps),
        (ahead.moment_body_nm - behind.moment_body_nm) / (2.0 * kStepMps);
  }
  return columns;
}

bool WrenchResidual::update(const sensing::SensorSample& s, const Eigen::Vector2d& wind_ne_mps, const ActuatorVector& actuator_state,
                            double dynamic_pressure_pa) {
  actuator_wrench_ = model_.wrench(actuator_state, dynamic_pressure_pa);
  const control::AeroWrench aero = aero_.estimate(velocity_body_mps(s, wind_ne_mps), airspeed_mps(s), s.gyro_body_radps);
  const Eigen::Vector3d& w = s.gyro_body_radps;

  // Per-sample terms whose window mean enters the residual; the angular acceleration term
  // is added from the gyro ring below.
  Wrench term;
  term.head<3>() = mass_kg_ * s.accel_body_mps2 - actuator_wrench_.head<3>() - aero.force_body_n;
  term.tail<3>() = w.cross(inertia_kgm2_ * w) - actuator_wrench_.tail<3>() - aero.moment_body_nm;

  const int slots = window_ + 1;
  // The slot about to be overwritten is the sample N steps back (once the ring is full).
  const int oldest = head_;
  if (filled_ == slots) {
    sum_ -= rhs_[static_cast<std::size_t>(oldest)];
    state_sum_ -= state_[static_cast<std::size_t>(oldest)];
  }
  rhs_[static_cast<std::size_t>(head_)] = term;
  gyro_[static_cast<std::size_t>(head_)] = w;
  state_[static_cast<std::size_t>(head_)] = actuator_state;
  sum_ += term;
  state_sum_ += actuator_state;
  head_ = (head_ + 1) % slots;
  if (filled_ < slots) ++filled_;
  if (filled_ < slots) return false;

  // Ring full: slot head_ now holds sample k-N (the oldest), and the sum covers k-N..k.
  // The mean uses the N newest samples: remove the oldest from the sum for the mean.
  const Wrench& oldest_term = rhs_[static_cast<std::size_t>(head_)];
  const Wrench mean = (sum_ - oldest_term) / window_;
  window_state_ = (state_sum_ - state_[static_cast<std::size_t>(head_)]) / window_;
  const Eigen::Vector3d angular_acceleration = (w - gyro_[static_cast<std::size_t>(head_)]) / (window_ * dt_s_);
  residual_ = mean;
  residual_.tail<3>() += inertia_kgm2_ * angular_acceleration;
  return true;
}

}  // namespace vtol::identification
