// Rigid-body physics of the plant: hover trim, free fall, angular acceleration under a
// pure moment, a steady glide, and bit-identical reruns.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_support.hpp"
#include "vtol/sim/trim.hpp"

namespace vtol::sim {
namespace {

using test::plant_config;
using test::tiltrotor;

// Mean vertical acceleration (NED, m/s^2) of a vehicle started at rest with every rotor
// at `thrust_n` (spun up already), over 0.2 s.
double vertical_acceleration_at(double thrust_n) {
  Scenario s = test::resting_in_air(30.0);
  for (int r = 0; r < tiltrotor().rotor_count(); ++r) s.initial.actuators[tiltrotor().thrust_index(r)] = thrust_n;
  TiltrotorPlant plant(tiltrotor(), plant_config(), s);
  test::run_for(plant, 0.2);
  return plant.vehicle_state().velocity_ned_mps.z() / 0.2;
}

TEST(PlantPhysics, HoverTrimThrustEqualsWeightWithinHalfAPercent) {
  // Find the per-rotor thrust at which the plant neither climbs nor sinks (secant on the
  // measured acceleration), independently of the trim solver.
  double t0 = 10.0, t1 = 14.0;
  double a0 = vertical_acceleration_at(t0), a1 = vertical_acceleration_at(t1);
  for (int i = 0; i < 4 && std::abs(a1) > 1e-9; ++i) {
    const double t2 = t1 - a1 * (t1 - t0) / (a1 - a0);
    t0 = t1;
    a0 = a1;
    t1 = t2;
    a1 = vertical_acceleration_at(t1);
  }
  const double total = t1 * tiltrotor().rotor_count();
  EXPECT_NEAR(total / tiltrotor().weight_n(), 1.0, 0.005);
  // And the trim the scenarios start from holds the vehicle still for a second.
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::hover_at(10.0));
  test::run_for(plant, 1.0);
  const auto& truth = plant.vehicle_state();
  EXPECT_LT(truth.acceleration_ned_mps2.norm(), 0.005 * tiltrotor().gravity_mps2);
  EXPECT_LT((truth.position_ned_m - Eigen::Vector3d(0, 0, -10)).norm(), 1e-3);
  double thrust_sum = 0.0;
  for (int r = 0; r < tiltrotor().rotor_count(); ++r) thrust_sum += plant.actuator_state().value[r];
  EXPECT_NEAR(thrust_sum / tiltrotor().weight_n(), 1.0, 0.005);
  // The specific force an ideal accelerometer reads in hover is -g along body z.
  EXPECT_NEAR(truth.specific_force_body_mps2.z(), -tiltrotor().gravity_mps2, 0.005 * tiltrotor().gravity_mps2);
}

TEST(PlantPhysics, FreeFallAtG) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::resting_in_air(100.0));
  const double g = tiltrotor().gravity_mps2;
  // Over the first 20 ms the airspeed stays below 0.2 m/s, so drag is negligible.
  test::run_for(plant, 0.02);
  const auto& truth = plant.vehicle_state();
  EXPECT_NEAR(truth.acceleration_ned_mps2.z(), g, 1e-3 * g);
  EXPECT_NEAR(truth.acceleration_ned_mps2.x(), 0.0, 1e-3 * g);
  EXPECT_NEAR(truth.velocity_ned_mps.z(), g * 0.02, 1e-3 * g * 0.02);
  // DART integrates semi-implicitly (velocity first): after n steps the drop is
  // g dt^2 n (n + 1) / 2, half a step ahead of g t^2 / 2.
  const double dt = plant.physics_dt_s();
  const double n = std::round(0.02 / dt);
  EXPECT_NEAR(truth.position_ned_m.z() + 100.0, g * dt * dt * n * (n + 1.0) / 2.0, 1e-3 * g * 0.02 * 0.02);
  EXPECT_LT(truth.specific_force_body_mps2.norm(), 1e-3 * g);  // an accelerometer in free fall reads 0
  EXPECT_FALSE(truth.on_ground);
}

TEST(PlantPhysics, PureBodyMomentGivesInverseInertiaTimesTorque) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::hover_at(30.0));
  const Eigen::Vector3d torque(0.4, -0.3, 0.2);
  plant.set_disturbance({Eigen::Vector3d::Zero(), torque});
  plant.step_physics();
  const Eigen::Vector3d expected = tiltrotor().inertia_kgm2.inverse() * torque;
  const Eigen::Vector3d measured = plant.vehicle_state().angular_acceleration_body_radps2;
  EXPECT_LT((measured - expected).norm(), 1e-3 * expected.norm()) << measured.transpose() << " vs " << expected.transpose();
  // A pure moment does not move the centre of gravity.
  EXPECT_LT(plant.vehicle_state().acceleration_ned_mps2.norm(), 1e-6);
}

TEST(PlantPhysics, ThrustActsAlongEachArm) {
  // All arms tilted fully forward, 10 N each, at rest in still air: the first milliseconds
  // accelerate forward at 4 T / m while gravity acts alone vertically.
  const auto& v = tiltrotor();
  Scenario s = test::resting_in_air(50.0);
  for (int r = 0; r < v.rotor_count(); ++r) {
    s.initial.actuators[v.thrust_index(r)] = 10.0;
    s.initial.actuators[v.tilt_index(r)] = M_PI / 2;
  }
  TiltrotorPlant plant(v, plant_config(), s);
  test::run_for(plant, 0.005);
  const Eigen::Vector3d a = plant.vehicle_state().acceleration_ned_mps2;
  EXPECT_NEAR(a.x(), 4.0 * 10.0 / v.mass_kg, 0.01);
  EXPECT_NEAR(a.z(), v.gravity_mps2, 0.01);
  EXPECT_NEAR(a.y(), 0.0, 1e-6);
}

TEST(PlantPhysics, RotorDragTorqueYawsAgainstTheSpin) {
  // Hover thrust plus 2 N on each counter-clockwise rotor, motors already at speed: their
  // reaction torque turns the body clockwise seen from above (positive yaw) at
  // alpha_z = 2 c dT / Izz. Measured over the first 10 ms, before the rotation itself
  // brings rotor H-force and plate damping in.
  const auto& v = tiltrotor();
  Scenario s = test::resting_in_air(30.0);
  int ccw = 0;
  for (int r = 0; r < v.rotor_count(); ++r) {
    const bool counter_clockwise = v.rotors[r].spin == vehicle::SpinDirection::kCounterClockwise;
    s.initial.actuators[v.thrust_index(r)] = v.weight_n() / v.rotor_count() + (counter_clockwise ? 2.0 : 0.0);
    ccw += counter_clockwise ? 1 : 0;
  }
  ASSERT_EQ(ccw, 2);
  TiltrotorPlant plant(v, plant_config(), s);
  test::run_for(plant, 0.01);
  const double yaw_acceleration = plant.vehicle_state().angular_velocity_body_radps.z() / 0.01;
  const double expected = 2.0 * v.rotors[0].drag_torque_coefficient_m * 2.0 / v.inertia_kgm2(2, 2);
  EXPECT_NEAR(yaw_acceleration / expected, 1.0, 0.005);
  // Next to no roll or pitch.
  EXPECT_LT(plant.vehicle_state().angular_velocity_body_radps.head<2>().norm(), 1e-3 * yaw_acceleration * 0.01);
}

TEST(PlantPhysics, GlideAtTrimSpeedLiftBalancesWeight) {
  const auto& v = tiltrotor();
  const StaticForceModel model(v, plant_config().rotor_drag_coefficient);
  const double airspeed = v.envelope.cruise_airspeed_mps;
  const TrimResult glide = solve_glide_trim(model, airspeed);
  ASSERT_TRUE(glide.converged);
  const double gamma = glide.flight_path_angle_rad;
  ASSERT_LT(gamma, 0.0);  // power off: descending

  Scenario s = test::resting_in_air(200.0);
  s.initial.euler_rpy_rad = Eigen::Vector3d(0.0, glide.pitch_rad, 0.0);
  s.initial.velocity_ned_mps = airspeed * Eigen::Vector3d(std::cos(gamma), 0.0, -std::sin(gamma));
  s.initial.actuators = glide.actuators;
  TiltrotorPlant plant(v, plant_config(), s);
  test::run_for(plant, 2.0);
  const auto& truth = plant.vehicle_state();
  EXPECT_NEAR(truth.airspeed_mps, airspeed, 0.01 * airspeed);
  EXPECT_NEAR(truth.angle_of_attack_rad, glide.angle_of_attack_rad, 0.005);
  EXPECT_LT(truth.acceleration_ned_mps2.norm(), 0.02 * v.gravity_mps2);
  // Lift: the aerodynamic force normal to the flight path in the symmetry plane. The
  // accelerometer reads aerodynamic force / mass (no thrust in a glide).
  const Eigen::Matrix3d body_to_ned = truth.attitude_body_to_ned.toRotationMatrix();
  const Eigen::Vector3d air_velocity_ned = truth.velocity_ned_mps - truth.wind_ned_mps;
  const Eigen::Vector3d path = air_velocity_ned.normalized();
  const Eigen::Vector3d up_normal = Eigen::Vector3d::UnitY().cross(path).normalized();  // normal to the path, upward
  const Eigen::Vector3d aero_force_ned = v.mass_kg * body_to_ned * truth.specific_force_body_mps2;
  const double lift = aero_force_ned.dot(up_normal);
  EXPECT_NEAR(lift / (v.weight_n() * std::cos(gamma)), 1.0, 0.01);
  ASSERT_LT(up_normal.z(), 0.0);  // the normal points up (NED z < 0)
}

// A cruise trim in a 3 m/s wind from the east on a northbound track: the ground velocity
// points north (the track), the air flows along the nose (no sideslip), so the nose is
// turned 9.5 deg into the wind; at rest the same trim points the nose north.
TEST(PlantPhysics, CruiseTrimInACrosswindCrabsOntoTheTrack) {
  const auto& v = tiltrotor();
  Scenario s = test::resting_in_air(50.0);
  s.initial.trim = InitialTrim::kCruise;
  s.initial.airspeed_mps = 18.0;
  s.wind.mean_ned_mps = Eigen::Vector3d(0.0, -3.0, 0.0);
  TiltrotorPlant plant(v, plant_config(), s);
  const auto& truth = plant.vehicle_state();
  EXPECT_NEAR(std::atan2(truth.velocity_ned_mps.y(), truth.velocity_ned_mps.x()), 0.0, 1e-6);
  EXPECT_NEAR(truth.sideslip_rad, 0.0, 1e-6);
  EXPECT_NEAR(truth.airspeed_mps, 18.0, 1e-6);
  EXPECT_NEAR(truth.euler_rpy_rad.z(), std::asin(3.0 / (18.0 * std::cos(truth.angle_of_attack_rad - truth.euler_rpy_rad.y()))), 2e-3);
  s.wind.mean_ned_mps.setZero();
  TiltrotorPlant still(v, plant_config(), s);
  EXPECT_NEAR(still.vehicle_state().euler_rpy_rad.z(), 0.0, 1e-12);
}

// Two runs with the same scenario, seed and command sequence: identical states. A third
// with another seed: different wind, different states.
std::vector<plant::VehicleTruth> gusty_run(std::uint64_t seed) {
  Scenario s = load_scenario("config/sim/gusty_hover.yaml", tiltrotor());
  s.seed = seed;
  TiltrotorPlant plant(tiltrotor(), plant_config(), s);
  ActuatorCommand cmd = plant.command();
  std::vector<plant::VehicleTruth> states;
  for (int k = 0; k < 500; ++k) {
    cmd.value[tiltrotor().tilt_index(1)] = 0.05 * std::sin(0.02 * k);
    cmd.value[tiltrotor().thrust_index(2)] += 0.001;
    plant.apply_command(cmd);
    plant.step_control_period();
    states.push_back(plant.vehicle_state());
  }
  return states;
}

bool identical(const plant::VehicleTruth& a, const plant::VehicleTruth& b) {
  return a.physics_step == b.physics_step && a.position_ned_m == b.position_ned_m && a.velocity_ned_mps == b.velocity_ned_mps &&
         a.acceleration_ned_mps2 == b.acceleration_ned_mps2 && a.attitude_body_to_ned.coeffs() == b.attitude_body_to_ned.coeffs() &&
         a.angular_velocity_body_radps == b.angular_velocity_body_radps && a.specific_force_body_mps2 == b.specific_force_body_mps2 &&
         a.wind_ned_mps == b.wind_ned_mps && a.airspeed_mps == b.airspeed_mps && a.angle_of_attack_rad == b.angle_of_attack_rad &&
         a.sideslip_rad == b.sideslip_rad && a.on_ground == b.on_ground && a.crashed == b.crashed;
}

TEST(PlantPhysics, SameSeedGivesBitIdenticalStates) {
  const auto first = gusty_run(21), second = gusty_run(21), other = gusty_run(22);
  ASSERT_EQ(first.size(), second.size());
  for (std::size_t k = 0; k < first.size(); ++k) ASSERT_TRUE(identical(first[k], second[k])) << "control step " << k;
  EXPECT_FALSE(identical(first.back(), other.back()));
  EXPECT_NE(first.back().wind_ned_mps, other.back().wind_ned_mps);
}

}  // namespace
}  // namespace vtol::sim
