// Plate-model estimate of the airframe aerodynamic wrench (see airframe_aero_estimate.hpp).
#include "vtol/control/airframe_aero_estimate.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::control {

AirframeAeroEstimate::AirframeAeroEstimate(const vehicle::VehicleDescription& vehicle, const AeroEstimateConfig& config)
    : plates_(vehicle.plates),
      air_density_kgpm3_(vehicle.air_density_kgpm3),
      fuselage_drag_area_m2_(vehicle.fuselage_drag_area_m2),
      damping_nm_per_radps_per_pa_(vehicle.damping_nm_per_radps_per_pa),
      config_(config) {
  min_stall_alpha_rad_ = M_PI / 2;
  for (const auto& p : plates_) {
    if (p.normal_body.dot(-Eigen::Vector3d::UnitZ()) < 0.99) continue;  // only horizontal plates lift
    horizontal_slope_area_m2_ += p.area_m2 * p.lift_slope_per_rad;
    horizontal_offset_area_m2_ -= p.area_m2 * p.lift_slope_per_rad * p.zero_lift_alpha_rad;
    min_stall_alpha_rad_ = std::min(min_stall_alpha_rad_, p.stall_alpha_rad);
  }
}

double AirframeAeroEstimate::lift_coefficient(const vehicle::PlateDescription& p, double alpha_rad) {
  if (std::abs(alpha_rad) > M_PI / 2) return 0.0;  // flow from behind: no useful lift
  if (alpha_rad > p.stall_alpha_rad) {
    const double at_stall = p.lift_slope_per_rad * (p.stall_alpha_rad - p.zero_lift_alpha_rad);
    return std::max(0.0, at_stall + p.post_stall_lift_slope_per_rad * (alpha_rad - p.stall_alpha_rad));
  }
  if (alpha_rad < -p.stall_alpha_rad) {
    const double at_stall = p.lift_slope_per_rad * (-p.stall_alpha_rad - p.zero_lift_alpha_rad);
    return std::min(0.0, at_stall - p.post_stall_lift_slope_per_rad * (-p.stall_alpha_rad - alpha_rad));
  }
  return p.lift_slope_per_rad * (alpha_rad - p.zero_lift_alpha_rad);
}

AeroWrench AirframeAeroEstimate::estimate(const Eigen::Vector3d& velocity_body_mps, double airspeed_mps,
                                          const Eigen::Vector3d& rate_body_radps) const {
  AeroWrench out;
  const double fade = std::clamp((airspeed_mps - config_.min_airspeed_mps) /
                                     (config_.full_airspeed_mps - config_.min_airspeed_mps), 0.0, 1.0);
  if (fade <= 0.0) return out;
  // Flow direction from the ground velocity (no wind); straight ahead when it is unknown.
  const double speed = velocity_body_mps.norm();
  const Eigen::Vector3d direction = speed > 0.5 ? Eigen::Vector3d(velocity_body_mps / speed) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d v = direction * airspeed_mps;
  const double q_pa = 0.5 * air_density_kgpm3_ * airspeed_mps * airspeed_mps;
  out.dynamic_pressure_pa = q_pa;
  out.alpha_rad = std::atan2(v.z(), v.x());

  for (const auto& p : plates_) {
    // In-plane flow: the span component produces no lift.
    const Eigen::Vector3d v_plane = v - v.dot(p.span_axis_body) * p.span_axis_body;
    const double v_plane_mps = v_plane.norm();
    if (v_plane_mps < 1e-3) continue;
    const Eigen::Vector3d chord = p.normal_body.cross(p.span_axis_body);  // forward along the plate
    const double alpha = std::atan2(-v_plane.dot(p.normal_body), v_plane.dot(chord));
    const double cl = lift_coefficient(p, alpha);
    const double cd = p.drag_zero + p.induced_drag_factor * cl * cl;
    const Eigen::Vector3d flow_dir = v_plane / v_plane_mps;
    const Eigen::Vector3d lift_dir = p.span_axis_body.cross(flow_dir).normalized();
    const double q_plate = 0.5 * air_density_kgpm3_ * v_plane_mps * v_plane_mps;
    const Eigen::Vector3d force = q_plate * p.area_m2 * (cl * lift_dir - cd * flow_dir);
    out.force_body_n += force;
    out.moment_body_nm += p.centre_of_pressure_body_m.cross(force);
  }
  out.force_body_n -= q_pa * fuselage_drag_area_m2_ * direction;
  out.moment_body_nm -= q_pa * damping_nm_per_radps_per_pa_.cwiseProduct(rate_body_radps);
  out.force_body_n *= fade;
  out.moment_body_nm *= fade;
  return out;
}

double AirframeAeroEstimate::trim_alpha_rad(double lift_n, double airspeed_mps) const {
  const double q_pa = 0.5 * air_density_kgpm3_ * airspeed_mps * airspeed_mps;
  if (q_pa < 1e-6 || horizontal_slope_area_m2_ <= 0.0) return min_stall_alpha_rad_;
  const double alpha = (lift_n / q_pa - horizontal_offset_area_m2_) / horizontal_slope_area_m2_;
  return std::clamp(alpha, -min_stall_alpha_rad_, min_stall_alpha_rad_);
}

}  // namespace vtol::control
