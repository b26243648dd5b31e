// Test-only ideal rigid-body plant (see ideal_plant.hpp).
#include "ideal_plant.hpp"

#include <algorithm>
#include <cmath>

#include "vtol/control/rotation.hpp"

namespace vtol::control::test {

IdealPlant::IdealPlant(const vehicle::VehicleDescription& vehicle, const TestAeroModel& aero)
    : mass_kg_(vehicle.mass_kg),
      gravity_mps2_(vehicle.gravity_mps2),
      inertia_kgm2_(vehicle.inertia_kgm2),
      inertia_inverse_(vehicle.inertia_kgm2.inverse()),
      aero_(aero) {
  specific_force_body_ = Eigen::Vector3d(0.0, 0.0, -gravity_mps2_);
}

void IdealPlant::aero_wrench(const PlantState& s, Eigen::Vector3d& force, Eigen::Vector3d& moment) const {
  force.setZero();
  moment.setZero();
  if (!aero_.enabled) return;
  const Eigen::Vector3d v = s.attitude.conjugate() * s.velocity_ned_mps;  // body, still air
  const double speed = v.norm();
  if (speed < 0.5) return;
  const double q_pa = 0.5 * aero_.air_density_kgpm3 * speed * speed;
  const Eigen::Vector3d flow = v / speed;
  // Wing: incidence in the x-z plane, lift perpendicular to the flow in that plane.
  const double vxz = std::hypot(v.x(), v.z());
  if (vxz > 0.5) {
    const double alpha = std::atan2(v.z(), v.x());
    const double cl = std::clamp(aero_.lift_slope_per_rad * (alpha - aero_.zero_lift_alpha_rad), -aero_.cl_max, aero_.cl_max);
    const double cd = aero_.drag_zero + aero_.induced_drag_factor * cl * cl;
    const double q_xz = 0.5 * aero_.air_density_kgpm3 * vxz * vxz;
    const Eigen::Vector3d flow_xz(v.x() / vxz, 0.0, v.z() / vxz);
    const Eigen::Vector3d lift_dir(flow_xz.z(), 0.0, -flow_xz.x());  // y x flow: up at level
    const Eigen::Vector3d wing = q_xz * aero_.wing_area_m2 * (cl * lift_dir - cd * flow_xz);
    force += wing;
    moment += aero_.wing_centre_of_pressure_body_m.cross(wing);
  }
  // Vertical tail: side force against sideslip (weathercock stability), stalled beyond
  // 0.35 rad.
  const double beta = std::clamp(std::asin(std::clamp(v.y() / speed, -1.0, 1.0)), -0.35, 0.35);
  const Eigen::Vector3d tail(0.0, -q_pa * aero_.side_force_area_slope_m2 * beta, 0.0);
  force += tail;
  moment += aero_.tail_centre_of_pressure_body_m.cross(tail);
  force -= q_pa * aero_.fuselage_drag_area_m2 * flow;
  moment -= q_pa * aero_.damping_nm_per_radps_per_pa.cwiseProduct(s.rate_body_radps);
}

IdealPlant::Derivative IdealPlant::derivative(const PlantState& s, const WrenchSetpoint& wrench) const {
  Eigen::Vector3d aero_force, aero_moment;
  aero_wrench(s, aero_force, aero_moment);
  Derivative d;
  d.dp = s.velocity_ned_mps;
  d.dv = (s.attitude * (wrench.force_body_n + aero_force) + disturbance_ned_n_) / mass_kg_ +
         Eigen::Vector3d(0.0, 0.0, gravity_mps2_);
  const Eigen::Quaterniond omega(0.0, s.rate_body_radps.x(), s.rate_body_radps.y(), s.rate_body_radps.z());
  const Eigen::Quaterniond qdot = s.attitude * omega;  // q' = 1/2 q (x) (0, w)
  d.dq = 0.5 * Eigen::Vector4d(qdot.w(), qdot.x(), qdot.y(), qdot.z());
  const Eigen::Vector3d& w = s.rate_body_radps;
  d.dw = inertia_inverse_ * (wrench.moment_body_nm + aero_moment - w.cross(inertia_kgm2_ * w));
  return d;
}

PlantState IdealPlant::advance(const PlantState& s, const Derivative& d, double h) {
  PlantState out;
  out.position_ned_m = s.position_ned_m + h * d.dp;
  out.velocity_ned_mps = s.velocity_ned_mps + h * d.dv;
  const Eigen::Vector4d q = Eigen::Vector4d(s.attitude.w(), s.attitude.x(), s.attitude.y(), s.attitude.z()) + h * d.dq;
  out.attitude = Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized();
  out.rate_body_radps = s.rate_body_radps + h * d.dw;
  return out;
}

void IdealPlant::contact_ground() {
  // Flat ground at z = 0: no penetration; resting on it, no sliding and no rotation (the
  // gear holds the vehicle) until the thrust lifts it.
  if (state_.position_ned_m.z() < 0.0) {
    on_ground_ = false;
    return;
  }
  if (!on_ground_) touchdown_speed_mps_ = std::max(touchdown_speed_mps_, state_.velocity_ned_mps.z());
  on_ground_ = true;
  state_.position_ned_m.z() = 0.0;
  state_.velocity_ned_mps = Eigen::Vector3d(0.0, 0.0, std::min(0.0, state_.velocity_ned_mps.z()));
  state_.rate_body_radps.setZero();
}

void IdealPlant::step(const WrenchSetpoint& commanded, double dt_s) {
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt_s / 1e-3 - 1e-9)));
  const double h = dt_s / substeps;
  const Eigen::Vector3d v_before = state_.velocity_ned_mps;
  for (int i = 0; i < substeps; ++i) {
    if (wrench_time_constant_s_ > 0.0) {
      const double k = 1.0 - std::exp(-h / wrench_time_constant_s_);
      applied_.force_body_n += k * (commanded.force_body_n - applied_.force_body_n);
      applied_.moment_body_nm += k * (commanded.moment_body_nm - applied_.moment_body_nm);
    } else {
      applied_ = commanded;
    }
    const WrenchSetpoint& wrench = applied_;
    const PlantState& s = state_;
    const Derivative k1 = derivative(s, wrench);
    const Derivative k2 = derivative(advance(s, k1, h / 2), wrench);
    const Derivative k3 = derivative(advance(s, k2, h / 2), wrench);
    const Derivative k4 = derivative(advance(s, k3, h), wrench);
    Derivative sum;
    sum.dp = (k1.dp + 2 * k2.dp + 2 * k3.dp + k4.dp) / 6;
    sum.dv = (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv) / 6;
    sum.dq = (k1.dq + 2 * k2.dq + 2 * k3.dq + k4.dq) / 6;
    sum.dw = (k1.dw + 2 * k2.dw + 2 * k3.dw + k4.dw) / 6;
    state_ = advance(s, sum, h);
    contact_ground();
  }
  // Specific force = kinematic acceleration minus gravity, in body axes.
  const Eigen::Vector3d accel_ned = (state_.velocity_ned_mps - v_before) / dt_s;
  specific_force_body_ = state_.attitude.conjugate() * (accel_ned - Eigen::Vector3d(0.0, 0.0, gravity_mps2_));
}

SensorEstimate IdealPlant::sense() const {
  SensorEstimate s;
  s.accel_body_mps2 = specific_force_body_;
  s.gyro_body_radps = state_.rate_body_radps;
  const Eigen::Quaterniond& q = state_.attitude;
  s.attitude_q_wxyz = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  s.euler_rpy_rad = euler_rpy_from_quaternion(q);
  s.airspeed_valid = true;
  s.airspeed_mps = state_.velocity_ned_mps.norm();
  s.gnss_valid = true;
  s.position_ned_m = state_.position_ned_m;
  s.velocity_ned_mps = state_.velocity_ned_mps;
  return s;
}

}  // namespace vtol::control::test
