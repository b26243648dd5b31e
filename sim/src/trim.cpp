#include "vtol/sim/trim.hpp"

#include <cmath>

#include "min_norm_solver.hpp"

namespace vtol::sim {

namespace {

using detail::MinNormProblem;
using detail::solve_min_norm;

Eigen::VectorXd wrench_vector(const BodyWrench& w) {
  Eigen::VectorXd v(6);
  v << w.force_body_n, w.moment_body_nm;
  return v;
}

double max_thrust_fraction(const vehicle::VehicleDescription& v, const ActuatorValues& u) {
  double fraction = 0.0;
  for (int r = 0; r < v.rotor_count(); ++r) fraction = std::max(fraction, u[v.thrust_index(r)] / v.rotors[r].max_thrust_n);
  return fraction;
}

SurfaceDeflections surface_deflections(const vehicle::VehicleDescription& v, const ActuatorValues& u) {
  SurfaceDeflections deflection = SurfaceDeflections::Zero();
  for (std::size_t i = 0; i < v.surfaces.size(); ++i) deflection[static_cast<int>(i)] = u[v.surface_index(static_cast<int>(i))];
  return deflection;
}

int elevator_index(const vehicle::VehicleDescription& v) {
  const int index = v.actuator_index("elevator");
  if (index < 0) throw ConfigError(v.source_file, 0, "surfaces", "cruise and glide trim need a surface named 'elevator'");
  return index;
}

double collective_tilt_max(const vehicle::VehicleDescription& v) {
  double tilt_max = 1e9;
  for (const auto& r : v.rotors) tilt_max = std::min(tilt_max, r.tilt_max_rad);
  return tilt_max;
}

// Level or gliding flight in the vertical plane: x = [alpha, thrust per rotor, elevator,
// flight path angle]; the caller fixes what it does not solve for through the bounds.
TrimResult solve_longitudinal(const StaticForceModel& model, double airspeed_mps, double tilt_rad, bool powered) {
  const auto& v = model.vehicle();
  const int elevator = elevator_index(v);
  const auto& elevator_info = v.actuators[elevator];
  auto actuators_of = [&](const Eigen::VectorXd& x) {
    ActuatorValues u = ActuatorValues::Zero();
    for (int r = 0; r < v.rotor_count(); ++r) {
      u[v.thrust_index(r)] = x[1];
      u[v.tilt_index(r)] = tilt_rad;
    }
    u[elevator] = x[2];
    return u;
  };
  auto point_of = [&](const Eigen::VectorXd& x, Eigen::Vector3d& euler, Eigen::Vector3d& air_velocity) {
    euler = Eigen::Vector3d(0.0, x[0] + x[3], 0.0);  // pitch = alpha + flight path angle
    air_velocity = airspeed_mps * Eigen::Vector3d(std::cos(x[0]), 0.0, std::sin(x[0]));
  };
  MinNormProblem p;
  p.residual = [&](const Eigen::VectorXd& x) {
    Eigen::Vector3d euler, air_velocity;
    point_of(x, euler, air_velocity);
    const BodyWrench w = model.wrench(euler, air_velocity, actuators_of(x));
    Eigen::VectorXd r(3);
    r << w.force_body_n.x(), w.force_body_n.z(), w.moment_body_nm.y();
    return r;
  };
  double max_thrust = v.rotors[0].max_thrust_n;  // collective: the weakest rotor bounds it
  for (const auto& r : v.rotors) max_thrust = std::min(max_thrust, r.max_thrust_n);
  p.reference = Eigen::VectorXd::Zero(4);
  p.scale = Eigen::Vector4d(0.1, max_thrust, 0.1, 0.1);
  p.lower = Eigen::Vector4d(-0.5, 0.0, elevator_info.min, powered ? 0.0 : -1.0);
  p.upper = Eigen::Vector4d(0.5, powered ? max_thrust : 0.0, elevator_info.max, powered ? 0.0 : 0.5);
  const detail::MinNormSolution s = solve_min_norm(p);

  TrimResult t;
  t.actuators = actuators_of(s.x);
  Eigen::Vector3d euler, air_velocity;
  point_of(s.x, euler, air_velocity);
  const BodyWrench w = model.wrench(euler, air_velocity, t.actuators);
  t.residual_norm = w.force_body_n.norm() + w.moment_body_nm.norm();
  t.converged = s.converged && t.residual_norm < 1e-6;
  t.angle_of_attack_rad = s.x[0];
  t.flight_path_angle_rad = s.x[3];
  t.pitch_rad = euler.y();
  t.airspeed_mps = airspeed_mps;
  t.max_thrust_fraction = max_thrust_fraction(v, t.actuators);
  t.aerodynamic = model.aerodynamics().wrench(air_velocity, Eigen::Vector3d::Zero(), surface_deflections(v, t.actuators));
  return t;
}

}  // namespace

StaticForceModel::StaticForceModel(const vehicle::VehicleDescription& vehicle, double rotor_drag_coefficient)
    : vehicle_(vehicle), aero_(vehicle), rotor_drag_coefficient_(rotor_drag_coefficient) {}

BodyWrench StaticForceModel::wrench(const Eigen::Vector3d& euler_rpy_rad, const Eigen::Vector3d& air_velocity_body_mps,
                                    const ActuatorValues& u) const {
  BodyWrench total;
  for (int r = 0; r < vehicle_.rotor_count(); ++r) {
    const auto& rotor = vehicle_.rotors[r];
    const double thrust = u[vehicle_.thrust_index(r)];
    const double speed = std::sqrt(std::max(0.0, thrust) / rotor.thrust_coefficient_n_per_radps2);
    const RotorLoads loads = rotor_loads(rotor, thrust, speed, u[vehicle_.tilt_index(r)], air_velocity_body_mps, rotor_drag_coefficient_);
    total.force_body_n += loads.force_body_n;
    total.moment_body_nm += rotor.position_body_m.cross(loads.force_body_n) + loads.torque_body_nm;
  }
  total += aero_.wrench(air_velocity_body_mps, Eigen::Vector3d::Zero(), surface_deflections(vehicle_, u));
  const Eigen::Matrix3d body_to_ned = plant::attitude_from_euler_rpy(euler_rpy_rad).toRotationMatrix();
  total.force_body_n += body_to_ned.transpose() * Eigen::Vector3d(0.0, 0.0, vehicle_.weight_n());
  return total;
}

TrimResult solve_hover_trim(const StaticForceModel& model, int lost_rotor) {
  const auto& v = model.vehicle();
  TrimCondition condition;
  const int healthy = lost_rotor >= 0 ? v.rotor_count() - 1 : v.rotor_count();
  for (int r = 0; r < v.rotor_count(); ++r) condition.reference[v.thrust_index(r)] = r == lost_rotor ? 0.0 : v.weight_n() / healthy;
  if (lost_rotor >= 0) condition.faults.push_back({v.thrust_index(lost_rotor), FaultKind::kLoss, 0.0, 0.0});
  return solve_trim(model, condition);
}

TrimResult solve_trim(const StaticForceModel& model, const TrimCondition& condition) {
  const auto& v = model.vehicle();
  const int n = v.actuator_count();
  const bool flying = condition.airspeed_mps > 0.0;
  // x = [actuators 0..n-1, alpha]; alpha stays 0 in hover.
  auto actuators_of = [n](const Eigen::VectorXd& x) {
    ActuatorValues u = ActuatorValues::Zero();
    u.head(n) = x.head(n);
    return u;
  };
  auto air_velocity_of = [&](const Eigen::VectorXd& x) {
    return Eigen::Vector3d(condition.airspeed_mps * std::cos(x[n]), 0.0, condition.airspeed_mps * std::sin(x[n]));
  };
  MinNormProblem p;
  p.residual = [&](const Eigen::VectorXd& x) {
    return wrench_vector(model.wrench(Eigen::Vector3d(0.0, x[n], 0.0), air_velocity_of(x), actuators_of(x)));
  };
  p.reference = Eigen::VectorXd::Zero(n + 1);
  p.scale = Eigen::VectorXd::Ones(n + 1);
  p.lower = Eigen::VectorXd::Zero(n + 1);
  p.upper = Eigen::VectorXd::Zero(n + 1);
  for (int i = 0; i < n; ++i) {
    const auto& info = v.actuators[i];
    p.reference[i] = condition.reference[i];
    p.scale[i] = info.max - info.min;
    p.lower[i] = info.min;
    p.upper[i] = info.max;
  }
  p.reference[n] = condition.reference_alpha_rad;
  p.scale[n] = 0.1;
  p.lower[n] = flying ? -0.5 : 0.0;
  p.upper[n] = flying ? 0.5 : 0.0;
  for (const ActuatorFault& f : condition.faults) {
    if (f.kind == FaultKind::kLoss) {
      p.upper[f.actuator] = f.value * v.actuators[f.actuator].max;
    } else if (f.kind == FaultKind::kLock) {
      p.lower[f.actuator] = p.upper[f.actuator] = f.value;
    }
    p.reference[f.actuator] = std::max(p.lower[f.actuator], std::min(p.upper[f.actuator], p.reference[f.actuator]));
  }
  const detail::MinNormSolution s = solve_min_norm(p);
  TrimResult t;
  t.actuators = actuators_of(s.x);
  t.angle_of_attack_rad = s.x[n];
  t.pitch_rad = s.x[n];
  t.airspeed_mps = condition.airspeed_mps;
  t.residual_norm = p.residual(s.x).norm();
  t.converged = s.converged && t.residual_norm < 1e-6;
  t.max_thrust_fraction = max_thrust_fraction(v, t.actuators);
  t.aerodynamic = model.aerodynamics().wrench(air_velocity_of(s.x), Eigen::Vector3d::Zero(), surface_deflections(v, t.actuators));
  return t;
}

TrimResult solve_cruise_trim(const StaticForceModel& model, double airspeed_mps, double tilt_rad) {
  return solve_longitudinal(model, airspeed_mps, std::min(tilt_rad, collective_tilt_max(model.vehicle())), true);
}

TrimResult solve_glide_trim(const StaticForceModel& model, double airspeed_mps) {
  return solve_longitudinal(model, airspeed_mps, 0.0, false);
}

StallPoint wing_stall_point(const vehicle::VehicleDescription& v) {
  StallPoint best;
  const double area = v.wing_area_m2();
  // Scan the attached and early post-stall range in 0.1 mrad steps: area-weighted C_L.
  for (double alpha = -0.2; alpha <= 1.0; alpha += 1e-4) {
    double lift_area = 0.0;
    for (const auto& plate : v.plates) {
      if (plate.name.rfind("wing", 0) == 0) lift_area += plate_coefficients(plate, alpha).lift * plate.area_m2;
    }
    const double cl = lift_area / area;
    if (cl > best.max_lift_coefficient) {
      best.max_lift_coefficient = cl;
      best.alpha_at_max_rad = alpha;
    }
  }
  best.stall_speed_mps = std::sqrt(2.0 * v.weight_n() / (v.air_density_kgpm3 * area * best.max_lift_coefficient));
  return best;
}

}  // namespace vtol::sim
