#include "vtol/sim/tiltrotor_plant.hpp"

#include <array>
#include <cmath>

#include "dart_airframe.hpp"
#include "vtol/sim/actuator_dynamics.hpp"
#include "vtol/sim/aerodynamics.hpp"
#include "vtol/sim/trim.hpp"
#include "vtol/sim/wind.hpp"

namespace vtol::sim {

namespace {
constexpr int kMaxScheduledFaults = 32;
}  // namespace

struct TiltrotorPlant::Impl {
  Impl(const vehicle::VehicleDescription& v, const PlantConfig& c, const Scenario& s)
      : vehicle(v), config(c), dt_s(c.physics_dt_s()), aero(vehicle), wind(s.wind, s.seed, dt_s),
        dart(detail::build_dart_airframe(vehicle, config)) {
    for (const auto& r : vehicle.rotors) {
      motors.emplace_back(r.thrust_coefficient_n_per_radps2, r.time_constant_up_s, r.time_constant_down_s, dt_s);
      tilt_servos.emplace_back(r.tilt_min_rad, r.tilt_max_rad, r.tilt_rate_limit_radps, r.tilt_time_constant_s, dt_s);
    }
    for (const auto& sd : vehicle.surfaces) {
      surface_servos.emplace_back(sd.min_rad, sd.max_rad, sd.rate_limit_radps, sd.time_constant_s, dt_s);
    }
    if (vehicle.actuator_count() > kMaxActuators || static_cast<int>(vehicle.surfaces.size()) > kMaxSurfaces) {
      throw ConfigError(vehicle.source_file, 0, "surfaces", "more actuators or surfaces than the plant holds");
    }
    command.count = vehicle.actuator_count();
    actuators.count = vehicle.actuator_count();
  }

  const vehicle::VehicleDescription vehicle;
  const PlantConfig config;
  const double dt_s;
  AerodynamicModel aero;
  WindModel wind;
  detail::DartAirframe dart;
  std::vector<MotorModel> motors;
  std::vector<ServoModel> tilt_servos;
  std::vector<ServoModel> surface_servos;

  ActuatorCommand command;
  std::array<ActuatorFault, kMaxScheduledFaults> pending{};
  int pending_count = 0;
  BodyWrench disturbance;
  plant::VehicleTruth truth;
  plant::ActuatorTruth actuators;
  PlantCounters counters;
  std::uint64_t step = 0;
  Eigen::Vector3d wind_ned = Eigen::Vector3d::Zero();
  bool was_on_ground = false;

  void route_command();
  void set_initial_condition(const Scenario& s);
  void activate_due_faults(double time_s);
  void apply_fault(const ActuatorFault& f);
  void update_truth(const Eigen::Vector3d& velocity_before, const Eigen::Vector3d& omega_before, bool contact, bool airframe_contact);
};

void TiltrotorPlant::Impl::route_command() {
  for (int r = 0; r < vehicle.rotor_count(); ++r) {
    motors[r].command_thrust(command.value[vehicle.thrust_index(r)]);
    tilt_servos[r].command(command.value[vehicle.tilt_index(r)]);
  }
  for (std::size_t s = 0; s < surface_servos.size(); ++s) {
    surface_servos[s].command(command.value[vehicle.surface_index(static_cast<int>(s))]);
  }
}

void TiltrotorPlant::Impl::set_initial_condition(const Scenario& s) {
  const InitialCondition& ic = s.initial;
  Eigen::Vector3d euler = ic.euler_rpy_rad;
  Eigen::Vector3d velocity_ned = ic.velocity_ned_mps;
  ActuatorValues u = ic.actuators;
  if (ic.trim != InitialTrim::kNone) {
    const StaticForceModel model(vehicle, config.rotor_drag_coefficient);
    TrimResult trim;
    if (ic.trim == InitialTrim::kHover) {
      trim = solve_hover_trim(model);
    } else {
      trim = solve_cruise_trim(model, ic.airspeed_mps, M_PI / 2);
      // Flying the line in the mean wind as an aircraft arrives on it: air along the nose,
      // the nose turned into the wind until the ground track points along the given yaw.
      const double track_rad = ic.euler_rpy_rad.z();
      const Eigen::Vector3d air_velocity_body =
          ic.airspeed_mps * Eigen::Vector3d(std::cos(trim.angle_of_attack_rad), 0.0, std::sin(trim.angle_of_attack_rad));
      double yaw_rad = track_rad;
      for (int i = 0; i < 20; ++i) {
        euler = Eigen::Vector3d(0.0, trim.pitch_rad, yaw_rad);
        velocity_ned = plant::attitude_from_euler_rpy(euler).toRotationMatrix() * air_velocity_body + s.wind.mean_ned_mps;
        if (velocity_ned.head<2>().norm() < 1.0) break;  // a wind as fast as the air: no track to hold
        const double off_track = std::remainder(std::atan2(velocity_ned.y(), velocity_ned.x()) - track_rad, 2.0 * M_PI);
        if (std::abs(off_track) < 1e-9) break;
        yaw_rad -= off_track;
      }
    }
    if (!trim.converged) throw ConfigError(s.source_file, 0, "initial.trim", "no trim found for this vehicle");
    u = trim.actuators;
  }
  for (int i = 0; i < vehicle.actuator_count(); ++i) command.value[i] = u[i];
  route_command();
  for (int r = 0; r < vehicle.rotor_count(); ++r) {
    motors[r].reset_to_thrust(u[vehicle.thrust_index(r)]);
    tilt_servos[r].reset_to(u[vehicle.tilt_index(r)]);
    dart.tilt_joints[r]->setPosition(0, tilt_servos[r].position_rad());
    dart.tilt_joints[r]->setVelocity(0, 0.0);
  }
  for (std::size_t k = 0; k < surface_servos.size(); ++k) surface_servos[k].reset_to(u[vehicle.surface_index(static_cast<int>(k))]);

  const Eigen::Matrix3d body_to_ned = plant::attitude_from_euler_rpy(euler).toRotationMatrix();
  Eigen::Vector3d position = ic.position_ned_m;
  if (ic.on_ground) {
    // Lowest gear point exactly on the ground plane z = 0.
    double lowest = -1e9;
    for (const auto& g : vehicle.ground.gear_points_body_m) lowest = std::max(lowest, (body_to_ned * g).z());
    position = Eigen::Vector3d(ic.position_ned_m.x(), ic.position_ned_m.y(), -lowest);
    velocity_ned.setZero();
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = body_to_ned;
  pose.translation() = position;
  dart.root->setTransform(pose);
  dart.root->setLinearVelocity(velocity_ned);
  dart.root->setAngularVelocity(body_to_ned * (ic.on_ground ? Eigen::Vector3d::Zero() : ic.angular_velocity_body_radps));
  was_on_ground = ic.on_ground;
  wind_ned = s.wind.mean_ned_mps;
  update_truth(dart.airframe->getLinearVelocity(), dart.airframe->getAngularVelocity(dart::dynamics::Frame::World(), dart.airframe),
               ic.on_ground, false);
}

void TiltrotorPlant::Impl::apply_fault(const ActuatorFault& f) {
  const auto& info = vehicle.actuators[f.actuator];
  if (info.kind == vehicle::ActuatorKind::kRotorThrust) {
    motors[info.component].set_efficiency(f.value);
  } else if (info.kind == vehicle::ActuatorKind::kTilt) {
    tilt_servos[info.component].lock_at(f.value);
  } else {
    surface_servos[info.component].lock_at(f.value);
  }
  actuators.injected[f.actuator] = f.kind;
}

void TiltrotorPlant::Impl::activate_due_faults(double time_s) {
  // Half a step of tolerance so that a fault at t = k dt starts at step k exactly.
  int kept = 0;
  for (int i = 0; i < pending_count; ++i) {
    if (pending[i].at_time_s <= time_s + 0.5 * dt_s) {
      apply_fault(pending[i]);
    } else {
      pending[kept++] = pending[i];
    }
  }
  pending_count = kept;
}

void TiltrotorPlant::Impl::update_truth(const Eigen::Vector3d& velocity_before, const Eigen::Vector3d& omega_before, bool contact,
                                        bool airframe_contact) {
  namespace dd = dart::dynamics;
  const Eigen::Isometry3d& pose = dart.airframe->getWorldTransform();
  const Eigen::Matrix3d body_to_ned = pose.linear();
  plant::VehicleTruth& t = truth;
  t.physics_step = step;
  t.time_s = static_cast<double>(step) * dt_s;
  t.position_ned_m = pose.translation();
  t.velocity_ned_mps = dart.airframe->getLinearVelocity();
  t.angular_velocity_body_radps = dart.airframe->getAngularVelocity(dd::Frame::World(), dart.airframe);
  // Kinematic accelerations over the last step: they include contact impulses, which the
  // forward-dynamics accelerations DART keeps would miss.
  if (step > 0) {
    t.acceleration_ned_mps2 = (t.velocity_ned_mps - velocity_before) / dt_s;
    t.angular_acceleration_body_radps2 = (t.angular_velocity_body_radps - omega_before) / dt_s;
  }
  t.attitude_body_to_ned = Eigen::Quaterniond(body_to_ned);
  t.euler_rpy_rad = plant::euler_rpy_from_attitude(t.attitude_body_to_ned);
  t.specific_force_body_mps2 = body_to_ned.transpose() * (t.acceleration_ned_mps2 - Eigen::Vector3d(0.0, 0.0, vehicle.gravity_mps2));
  t.wind_ned_mps = wind_ned;
  const AirData air = air_data(body_to_ned.transpose() * (t.velocity_ned_mps - wind_ned));
  t.airspeed_mps = air.airspeed_mps;
  t.angle_of_attack_rad = air.angle_of_attack_rad;
  t.sideslip_rad = air.sideslip_rad;

  // Crash: airframe (not gear) on the ground, touchdown faster than the limit, or lying
  // on the ground tilted beyond the limit. Latched.
  const double touchdown_speed = velocity_before.z();
  const double tilt_from_level = std::acos(std::max(-1.0, std::min(1.0, body_to_ned(2, 2))));
  if (airframe_contact || (contact && !was_on_ground && touchdown_speed > vehicle.ground.crash_vertical_speed_mps) ||
      (contact && tilt_from_level > vehicle.ground.crash_tilt_rad)) {
    t.crashed = true;
  }
  t.on_ground = contact;
  was_on_ground = contact;

  for (int r = 0; r < vehicle.rotor_count(); ++r) {
    actuators.value[vehicle.thrust_index(r)] = motors[r].thrust_n();
    actuators.rotor_speed_radps[vehicle.thrust_index(r)] = motors[r].speed_radps();
    actuators.value[vehicle.tilt_index(r)] = dart.tilt_joints[r]->getPosition(0);
  }
  for (std::size_t k = 0; k < surface_servos.size(); ++k) {
    actuators.value[vehicle.surface_index(static_cast<int>(k))] = surface_servos[k].position_rad();
  }
}

TiltrotorPlant::TiltrotorPlant(const vehicle::VehicleDescription& vehicle, const PlantConfig& config, const Scenario& scenario)
    : impl_(std::make_unique<Impl>(vehicle, config, scenario)) {
  impl_->set_initial_condition(scenario);
  for (const ActuatorFault& f : scenario.faults) {
    if (inject(f) != InjectResult::kAccepted) {
      throw ConfigError(scenario.source_file, 0, "faults", "fault on actuator " + std::to_string(f.actuator) + " rejected by the plant");
    }
  }
  impl_->activate_due_faults(0.0);
}

TiltrotorPlant::~TiltrotorPlant() = default;

CommandReport TiltrotorPlant::apply_command(const ActuatorCommand& cmd) {
  Impl& p = *impl_;
  CommandReport report;
  ++p.counters.commands;
  if (cmd.count != p.vehicle.actuator_count()) {
    report.accepted = false;
    ++p.counters.commands_rejected;
    return report;
  }
  for (int i = 0; i < cmd.count; ++i) {
    const double value = cmd.value[i];
    if (!std::isfinite(value)) {
      ++report.rejected_nonfinite;  // keep the previous command of this actuator
      continue;
    }
    const auto& info = p.vehicle.actuators[i];
    const double limited = std::max(info.min, std::min(info.max, value));
    if (limited != value) ++report.clamped;
    p.command.value[i] = limited;
  }
  p.counters.values_rejected += static_cast<std::uint64_t>(report.rejected_nonfinite);
  p.counters.values_clamped += static_cast<std::uint64_t>(report.clamped);
  p.route_command();
  return report;
}

InjectResult TiltrotorPlant::inject(const ActuatorFault& fault) {
  Impl& p = *impl_;
  InjectResult result = check_fault(fault, p.vehicle);
  if (result == InjectResult::kAccepted && p.pending_count >= kMaxScheduledFaults) result = InjectResult::kTooManyFaults;
  if (result != InjectResult::kAccepted) {
    ++p.counters.faults_rejected;
    return result;
  }
  ++p.counters.faults_accepted;
  p.pending[p.pending_count++] = fault;
  return result;
}

void TiltrotorPlant::set_disturbance(const BodyWrench& wrench) { impl_->disturbance = wrench; }

void TiltrotorPlant::step_control_period() {
  const int substeps = impl_->config.substeps_per_control_period();
  plant::VehicleTruth& t = impl_->truth;
  Eigen::Vector3d acceleration_sum = Eigen::Vector3d::Zero();
  Eigen::Vector3d specific_force_sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < substeps; ++i) {
    step_physics();
    acceleration_sum += t.acceleration_ned_mps2;
    specific_force_sum += t.specific_force_body_mps2;
  }
  t.acceleration_ned_mps2 = acceleration_sum / substeps;
  t.specific_force_body_mps2 = specific_force_sum / substeps;
}

void TiltrotorPlant::step_physics() {
  namespace dd = dart::dynamics;
  Impl& p = *impl_;
  const double time_s = static_cast<double>(p.step) * p.dt_s;
  p.activate_due_faults(time_s);
  p.wind_ned = p.wind.step(time_s);

  dd::BodyNode* airframe = p.dart.airframe;
  const Eigen::Matrix3d body_to_ned = airframe->getWorldTransform().linear();
  const Eigen::Vector3d velocity_before = airframe->getLinearVelocity();
  const Eigen::Vector3d omega_before = airframe->getAngularVelocity(dd::Frame::World(), airframe);
  const Eigen::Vector3d air_velocity_body = body_to_ned.transpose() * (velocity_before - p.wind_ned);

  // Actuator dynamics over this step; the tilt joints are driven to the servo angle.
  for (std::size_t r = 0; r < p.motors.size(); ++r) {
    p.motors[r].step();
    const double tilt_before = p.dart.tilt_joints[r]->getPosition(0);
    p.dart.tilt_joints[r]->setCommand(0, (p.tilt_servos[r].step() - tilt_before) / p.dt_s);
  }
  SurfaceDeflections deflection = SurfaceDeflections::Zero();
  for (std::size_t k = 0; k < p.surface_servos.size(); ++k) deflection[static_cast<int>(k)] = p.surface_servos[k].step();

  // Forces for this step (DART clears external forces after every step).
  const BodyWrench aero = p.aero.wrench(air_velocity_body, omega_before, deflection);
  airframe->addExtForce(aero.force_body_n + p.disturbance.force_body_n, Eigen::Vector3d::Zero(), true, true);
  airframe->addExtTorque(aero.moment_body_nm + p.disturbance.moment_body_nm, true);
  for (std::size_t r = 0; r < p.motors.size(); ++r) {
    const auto& rotor = p.vehicle.rotors[r];
    const Eigen::Vector3d air_at_rotor = air_velocity_body + omega_before.cross(rotor.position_body_m);
    const RotorLoads loads = rotor_loads(rotor, p.motors[r].thrust_n(), p.motors[r].speed_radps(), p.dart.tilt_joints[r]->getPosition(0),
                                         air_at_rotor, p.config.rotor_drag_coefficient);
    // Loads are in airframe axes; the arm's own axes are turned by its tilt.
    dd::BodyNode* arm = p.dart.arms[r];
    const Eigen::Matrix3d arm_to_body = arm->getTransform(airframe).linear();
    arm->addExtForce(arm_to_body.transpose() * loads.force_body_n, Eigen::Vector3d::Zero(), true, true);
    arm->addExtTorque(arm_to_body.transpose() * loads.torque_body_nm, true);
  }

  p.dart.world->step();
  ++p.step;

  const auto& collisions = p.dart.world->getLastCollisionResult();
  bool airframe_contact = false;
  for (std::size_t i = 0; i < collisions.getNumContacts(); ++i) {
    if (detail::contact_touches(collisions.getContact(i), p.dart.crash_shapes)) airframe_contact = true;
  }
  p.update_truth(velocity_before, omega_before, collisions.isCollision(), airframe_contact);
}

const plant::VehicleTruth& TiltrotorPlant::vehicle_state() const { return impl_->truth; }
const plant::ActuatorTruth& TiltrotorPlant::actuator_state() const { return impl_->actuators; }
const PlantCounters& TiltrotorPlant::counters() const { return impl_->counters; }
const ActuatorCommand& TiltrotorPlant::command() const { return impl_->command; }
double TiltrotorPlant::time_s() const { return static_cast<double>(impl_->step) * impl_->dt_s; }
double TiltrotorPlant::physics_dt_s() const { return impl_->dt_s; }
double TiltrotorPlant::control_period_s() const { return impl_->config.substeps_per_control_period() * impl_->dt_s; }
const vehicle::VehicleDescription& TiltrotorPlant::vehicle() const { return impl_->vehicle; }

}  // namespace vtol::sim
