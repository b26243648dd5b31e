#include "vtol/sim/aerodynamics.hpp"

#include <algorithm>
#include <cmath>

namespace vtol::sim {

namespace {
constexpr double kMinSpeedSquared = 1e-12;  // below this the flow direction is undefined

double wrap_pi(double angle) { return std::remainder(angle, 2.0 * M_PI); }
}  // namespace

LiftDragCoefficients plate_coefficients(const vehicle::PlateDescription& plate, double alpha_rad) {
  const double alpha_e = wrap_pi(alpha_rad - plate.zero_lift_alpha_rad);
  const double magnitude = std::abs(alpha_e);
  const double sign = alpha_e < 0.0 ? -1.0 : 1.0;
  LiftDragCoefficients c;
  if (magnitude <= plate.stall_alpha_rad) {
    c.lift = plate.lift_slope_per_rad * alpha_e;
    c.drag = plate.drag_zero + plate.induced_drag_factor * c.lift * c.lift;
    return c;
  }
  const double flat_plate_lift = std::sin(2.0 * alpha_e);
  const double flat_plate_drag = 2.0 * std::sin(alpha_e) * std::sin(alpha_e);
  c.lift = flat_plate_lift;
  if (magnitude <= M_PI / 2) {
    const double post_stall = plate.lift_slope_per_rad * plate.stall_alpha_rad +
                              plate.post_stall_lift_slope_per_rad * (magnitude - plate.stall_alpha_rad);
    if (post_stall > std::abs(flat_plate_lift)) c.lift = sign * post_stall;
  }
  c.drag = std::max(plate.drag_zero + plate.induced_drag_factor * c.lift * c.lift, flat_plate_drag);
  return c;
}

AirData air_data(const Eigen::Vector3d& v) {
  AirData a;
  a.airspeed_mps = v.norm();
  a.angle_of_attack_rad = std::atan2(v.z(), v.x());
  a.sideslip_rad = a.airspeed_mps > 1e-6 ? std::asin(std::max(-1.0, std::min(1.0, v.y() / a.airspeed_mps))) : 0.0;
  return a;
}

AerodynamicModel::AerodynamicModel(const vehicle::VehicleDescription& vehicle)
    : air_density_(vehicle.air_density_kgpm3), fuselage_drag_area_m2_(vehicle.fuselage_drag_area_m2) {
  for (const auto& p : vehicle.plates) plates_.push_back({p, p.normal_body.cross(p.span_axis_body)});
  for (const auto& s : vehicle.surfaces) {
    Surface surface;
    for (std::size_t i = 0; i < vehicle.plates.size(); ++i) {
      if (vehicle.plates[i].name == s.plate) surface.plate = static_cast<int>(i);
    }
    surface.area_m2 = s.area_m2;
    surface.centre_of_pressure_body_m = s.centre_of_pressure_body_m;
    surface.lift_slope_per_rad = s.lift_slope_per_rad;
    // At zero incidence the plate's lift direction is its normal; the description gives the
    // force direction of a positive deflection, which is along or against it.
    surface.sign = s.force_axis_body.dot(vehicle.plates[surface.plate].normal_body) >= 0.0 ? 1.0 : -1.0;
    surfaces_.push_back(surface);
  }
}

BodyWrench AerodynamicModel::wrench(const Eigen::Vector3d& air_velocity_body_mps, const Eigen::Vector3d& angular_velocity_body_radps,
                                    const SurfaceDeflections& deflection_rad) const {
  BodyWrench total;
  // Local flow at a point r: the point moves through the air at v + omega x r; only the
  // component normal to the span axis makes lift (strip theory, infinite-span sections).
  struct LocalFlow {
    Eigen::Vector3d unit_velocity;  // in-plane velocity of the point relative to the air, unit
    double dynamic_pressure_pa;
    double alpha_rad;
  };
  auto flow_at = [&](const Plate& plate, const Eigen::Vector3d& r, LocalFlow& flow) {
    const Eigen::Vector3d& span = plate.description.span_axis_body;
    const Eigen::Vector3d v = air_velocity_body_mps + angular_velocity_body_radps.cross(r);
    const Eigen::Vector3d in_plane = v - v.dot(span) * span;
    const double speed_squared = in_plane.squaredNorm();
    if (speed_squared < kMinSpeedSquared) return false;
    flow.unit_velocity = in_plane / std::sqrt(speed_squared);
    flow.dynamic_pressure_pa = 0.5 * air_density_ * speed_squared;
    flow.alpha_rad = std::atan2(-in_plane.dot(plate.description.normal_body), in_plane.dot(plate.chord_forward_body));
    return true;
  };
  auto add_force = [&](const Eigen::Vector3d& r, const Eigen::Vector3d& f) {
    total.force_body_n += f;
    total.moment_body_nm += r.cross(f);
  };

  LocalFlow flow;
  for (const Plate& plate : plates_) {
    const Eigen::Vector3d& r = plate.description.centre_of_pressure_body_m;
    if (!flow_at(plate, r, flow)) continue;
    const LiftDragCoefficients c = plate_coefficients(plate.description, flow.alpha_rad);
    // Lift is normal to the flow, on the side of the plate normal for positive alpha:
    // (span x v_hat) . normal = v_hat . chord = cos(alpha).
    const Eigen::Vector3d lift_direction = plate.description.span_axis_body.cross(flow.unit_velocity);
    const double qs = flow.dynamic_pressure_pa * plate.description.area_m2;
    add_force(r, qs * (c.lift * lift_direction - c.drag * flow.unit_velocity));
  }
  for (std::size_t i = 0; i < surfaces_.size(); ++i) {
    const Surface& s = surfaces_[i];
    const Plate& plate = plates_[s.plate];
    if (!flow_at(plate, s.centre_of_pressure_body_m, flow)) continue;
    // The increment fades as the local flow turns away from the chord (none in reverse flow).
    const double effectiveness = std::max(0.0, std::cos(flow.alpha_rad - plate.description.zero_lift_alpha_rad));
    const double delta_lift = s.sign * s.lift_slope_per_rad * deflection_rad[static_cast<int>(i)] * effectiveness;
    const double delta_drag = plate.description.induced_drag_factor * delta_lift * delta_lift;
    const Eigen::Vector3d lift_direction = plate.description.span_axis_body.cross(flow.unit_velocity);
    add_force(s.centre_of_pressure_body_m,
              flow.dynamic_pressure_pa * s.area_m2 * (delta_lift * lift_direction - delta_drag * flow.unit_velocity));
  }
  // Fuselage, booms and gear: parasitic drag at the centre of gravity.
  total.force_body_n -= 0.5 * air_density_ * fuselage_drag_area_m2_ * air_velocity_body_mps.norm() * air_velocity_body_mps;
  return total;
}

RotorLoads rotor_loads(const vehicle::RotorDescription& rotor, double thrust_n, double speed_radps, double tilt_rad,
                       const Eigen::Vector3d& air_velocity_at_rotor_body_mps, double rotor_drag_coefficient) {
  const Eigen::Vector3d axis = vehicle::RotorDescription::thrust_direction_body(tilt_rad);
  const Eigen::Vector3d v_perp = air_velocity_at_rotor_body_mps - air_velocity_at_rotor_body_mps.dot(axis) * axis;
  RotorLoads loads;
  loads.force_body_n = thrust_n * axis - rotor_drag_coefficient * std::abs(speed_radps) * v_perp;
  loads.torque_body_nm = -rotor.spin_sign() * rotor.drag_torque_coefficient_m * thrust_n * axis;
  return loads;
}

}  // namespace vtol::sim
