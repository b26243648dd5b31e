// The body wrench the vehicle shows minus the wrench the flight code's models explain, once
// per control step (body FRD about the CG, Fx Fy Fz N, Mx My Mz N m):
//   measured force   = m mean(f_k)                         f: specific force (accelerometer)
//   measured moment  = J (w_k - w_k-N) / (N dt) + mean(w x J w)   Euler's equation, the
//                      angular acceleration as a difference over a window of N steps
//   explained        = mean(B-model wrench of the expected actuator state + airframe aero)
//   residual         = measured - explained, all means over the same N samples.
// Gravity does not appear: the accelerometer measures specific force. The airframe's own
// aerodynamics is control::AirframeAeroEstimate, its flow the GNSS velocity less the
// horizontal wind the caller has learned (zero: no wind); its error is the residual's slowly
// varying part, which the trigger's baseline removes.
// Ring buffers are fixed (kMaxWindowSteps); no allocation per step.
//
// What a learned mean wind cannot hold: a gust across the track or a vertical one turns the
// flow (sideslip, angle of attack) without the GNSS velocity or the pitot's airspeed
// showing it, and the airframe's response lands in the residual. wind_columns() is that
// response per m/s of unseen air velocity along body y and z (central differences of the
// same estimate), so the fit can ask whether a wind change explains a change as well as an
// actuator does (a lateral gust and a rudder act through the same fin).
#pragma once

#include <array>

#include "vtol/control/airframe_aero_estimate.hpp"
#include "vtol/identification/identification_config.hpp"
#include "vtol/identification/identification_types.hpp"
#include "vtol/vehicle/effectiveness.hpp"

namespace vtol::identification {

// The airframe's aerodynamic wrench per m/s of air velocity along body y (column 0) and
// body z (column 1) that neither the GNSS velocity nor the airspeed sees.
using WindColumns = Eigen::Matrix<double, 6, 2>;

class WrenchResidual {
 public:
  static constexpr int kMaxWindowSteps = 128;

  // A window longer than kMaxWindowSteps steps is a ConfigError naming residual.window_s.
  WrenchResidual(const vehicle::VehicleDescription& vehicle, const vehicle::EffectivenessModel& model,
                 const ResidualConfig& config, const std::string& source_file, double dt_s);

  // One sample with the actuators' expected physical state, in the horizontal wind
  // `wind_ne_mps` (north, east); true once the window is full (then residual() is this step's).
  bool update(const sensing::SensorSample& sample, const Eigen::Vector2d& wind_ne_mps, const ActuatorVector& actuator_state,
              double dynamic_pressure_pa);
  const Wrench& residual() const { return residual_; }
  // The expected actuator state averaged over the same N samples: the state the residual
  // was explained with. A fit against it sees no bias from actuators moving within the
  // window (the allocator drives the healthy ones hard right after a failure).
  const ActuatorVector& window_state() const { return window_state_; }
  // The explained actuator wrench of the latest sample (tests, diagnostics).
  const Wrench& actuator_wrench() const { return actuator_wrench_; }
  // At this sample's flow in that wind (zero where the estimate is faded out).
  WindColumns wind_columns(const sensing::SensorSample& sample, const Eigen::Vector2d& wind_ne_mps) const;
  void reset();

 private:
  const vehicle::EffectivenessModel& model_;
  control::AirframeAeroEstimate aero_;
  double mass_kg_;
  Eigen::Matrix3d inertia_kgm2_;
  double dt_s_;
  int window_ = 1;
  int filled_ = 0;
  int head_ = 0;  // next slot to write
  std::array<Eigen::Vector3d, kMaxWindowSteps + 1> gyro_{};
  std::array<Wrench, kMaxWindowSteps + 1> rhs_{};  // measured-side terms minus explained, per sample
  std::array<ActuatorVector, kMaxWindowSteps + 1> state_{};  // expected actuator state, per sample
  Wrench sum_ = Wrench::Zero();
  ActuatorVector state_sum_ = ActuatorVector::Zero();
  ActuatorVector window_state_ = ActuatorVector::Zero();
  Wrench residual_ = Wrench::Zero();
  Wrench actuator_wrench_ = Wrench::Zero();
};

}  // namespace vtol::identification
