// The flight code's estimate of the airframe's own aerodynamic wrench (wing and tail lift,
// drag, their moments about the CG, rotational damping), from the vehicle description's
// lifting plates. The controller subtracts it from the wrench it wants, so the actuators
// are asked only for what the airframe does not already do (see controller_io.hpp).
//
// Model per plate: incidence from the body-frame air velocity in the plate's plane (span
// component removed), C_L = a (alpha - alpha0) up to stall, then the post-stall slope down
// to zero lift (no reversed lift), C_D = C_D0 + k C_L^2, force at the centre of pressure;
// fuselage drag C_D A; damping -c q omega. Dynamic pressure from the measured airspeed. It
// assumes no wind (flow direction from the ground velocity) and zero surface deflection:
// control surfaces are the allocator's business. It is deliberately simpler than the
// plant's aerodynamics, and faded to zero at low airspeed, where the flow direction is
// meaningless (hover) and the estimate would only add noise.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "vtol/control/controller_config.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

namespace vtol::control {

struct AeroWrench {
  Eigen::Vector3d force_body_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_body_nm = Eigen::Vector3d::Zero();
  double dynamic_pressure_pa = 0.0;
  double alpha_rad = 0.0;             // angle of attack of the body x axis
};

class AirframeAeroEstimate {
 public:
  AirframeAeroEstimate(const vehicle::VehicleDescription& vehicle, const AeroEstimateConfig& config);

  // `velocity_body_mps`: the body's velocity through the air, body FRD (its direction sets
  // the flow; its magnitude is replaced by `airspeed_mps`). `rate_body_radps` for damping.
  AeroWrench estimate(const Eigen::Vector3d& velocity_body_mps, double airspeed_mps,
                      const Eigen::Vector3d& rate_body_radps) const;

  // Body angle of attack at which the horizontal lifting plates (normal along -z body) make
  // `lift_n` at `airspeed_mps` in the linear range, clamped to +-stall: the wing-borne trim.
  double trim_alpha_rad(double lift_n, double airspeed_mps) const;

  // Lift coefficient of one plate at incidence alpha (the curve described above).
  static double lift_coefficient(const vehicle::PlateDescription& plate, double alpha_rad);

 private:
  std::vector<vehicle::PlateDescription> plates_;
  double air_density_kgpm3_;
  double fuselage_drag_area_m2_;
  Eigen::Vector3d damping_nm_per_radps_per_pa_;
  AeroEstimateConfig config_;
  // Linear lift of the horizontal plates: L = q (slope_area (alpha) + offset_area).
  double horizontal_slope_area_m2_ = 0.0;
  double horizontal_offset_area_m2_ = 0.0;
  double min_stall_alpha_rad_ = 0.0;
};

}  // namespace vtol::control
