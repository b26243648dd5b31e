// Ground contact: landing on the gear, a hard impact, an airframe strike, taking off.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_support.hpp"

namespace vtol::sim {
namespace {

using test::plant_config;
using test::tiltrotor;

double gear_height_m() {
  double h = 0.0;
  for (const auto& g : tiltrotor().ground.gear_points_body_m) h = std::max(h, g.z());
  return h;
}

TEST(PlantContact, FallingVehicleStopsOnItsGear) {
  // From 0.5 m the gear touches down at ~2.6 m/s, below the 3 m/s crash limit.
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::resting_in_air(0.5));
  double touchdown_speed = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const double vz = plant.vehicle_state().velocity_ned_mps.z();
    plant.step_physics();
    if (plant.vehicle_state().on_ground && touchdown_speed == 0.0) touchdown_speed = vz;
  }
  const auto& truth = plant.vehicle_state();
  EXPECT_GT(touchdown_speed, 1.5);
  EXPECT_LT(touchdown_speed, tiltrotor().ground.crash_vertical_speed_mps);
  EXPECT_TRUE(truth.on_ground);
  EXPECT_FALSE(truth.crashed);
  EXPECT_LT(truth.velocity_ned_mps.norm(), 1e-3);
  EXPECT_NEAR(truth.position_ned_m.z(), -gear_height_m(), 2e-3);  // resting on the gear points
  EXPECT_LT(std::abs(truth.euler_rpy_rad.x()) + std::abs(truth.euler_rpy_rad.y()), 0.01);
  // At rest on the ground an accelerometer reads -g (the ground holds it up).
  EXPECT_NEAR(truth.specific_force_body_mps2.z(), -tiltrotor().gravity_mps2, 0.01);
}

TEST(PlantContact, HardImpactSetsCrashed) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), test::resting_in_air(4.0));
  double touchdown_speed = 0.0;
  while (!plant.vehicle_state().on_ground && plant.time_s() < 5.0) {
    touchdown_speed = plant.vehicle_state().velocity_ned_mps.z();
    plant.step_physics();
  }
  ASSERT_TRUE(plant.vehicle_state().on_ground);
  EXPECT_GT(touchdown_speed, tiltrotor().ground.crash_vertical_speed_mps);
  EXPECT_TRUE(plant.vehicle_state().crashed);
  // Latched: still crashed once at rest.
  test::run_for(plant, 1.0);
  EXPECT_TRUE(plant.vehicle_state().crashed);
}

TEST(PlantContact, WingStrikeIsACrash) {
  // Rolled 60 deg a few centimetres up: the wing tip, not the gear, meets the ground.
  Scenario s = test::resting_in_air(0.3);
  s.initial.euler_rpy_rad = Eigen::Vector3d(M_PI / 3, 0.0, 0.0);
  TiltrotorPlant plant(tiltrotor(), plant_config(), s);
  test::run_for(plant, 1.0);
  EXPECT_TRUE(plant.vehicle_state().crashed);
}

TEST(PlantContact, TakesOffFromTheGround) {
  TiltrotorPlant plant(tiltrotor(), plant_config(), load_scenario("config/sim/ground_idle.yaml", tiltrotor()));
  test::run_for(plant, 0.2);
  ASSERT_TRUE(plant.vehicle_state().on_ground);
  EXPECT_NEAR(plant.vehicle_state().position_ned_m.z(), -gear_height_m(), 2e-3);
  ActuatorCommand cmd = plant.command();
  for (int r = 0; r < tiltrotor().rotor_count(); ++r) cmd.value[r] = 1.2 * tiltrotor().weight_n() / tiltrotor().rotor_count();
  plant.apply_command(cmd);
  test::run_for(plant, 1.5);
  const auto& truth = plant.vehicle_state();
  EXPECT_FALSE(truth.on_ground);
  EXPECT_FALSE(truth.crashed);
  EXPECT_LT(truth.position_ned_m.z(), -gear_height_m() - 0.5);  // climbed more than half a metre
}

}  // namespace
}  // namespace vtol::sim
