// Scenario and plant configuration: every file of config/sim loads and starts a plant; bad
// files are ConfigErrors naming the field.
#include <gtest/gtest.h>

#include <filesystem>

#include "sim_test_support.hpp"

namespace vtol::sim {
namespace {

using test::plant_config;
using test::tiltrotor;

// The field a bad scenario text is reported against.
std::string failing_field(const std::string& yaml) {
  try {
    test::scenario_from(yaml);
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "<no error>";
}

const std::string kHead = "name: t\nseed: 1\nduration_s: 5\n";

TEST(ScenarioConfig, EveryScenarioFileLoadsAndStartsAPlant) {
  int scenarios = 0;
  for (const auto& entry : std::filesystem::directory_iterator("config/sim")) {
    const std::string path = entry.path().string();
    if (entry.path().extension() != ".yaml" || entry.path().filename() == "plant.yaml") continue;
    const Scenario s = load_scenario(path, tiltrotor());
    TiltrotorPlant plant(tiltrotor(), plant_config(), s);
    plant.step_control_period();
    EXPECT_FALSE(plant.vehicle_state().crashed) << path;
    ++scenarios;
  }
  EXPECT_GE(scenarios, 7);
}

TEST(ScenarioConfig, CruiseTrimStartsLevelAtTheRequestedAirspeed) {
  const Scenario s = load_scenario("config/sim/cruise.yaml", tiltrotor());
  TiltrotorPlant plant(tiltrotor(), plant_config(), s);
  test::run_for(plant, 2.0);
  const auto& truth = plant.vehicle_state();
  EXPECT_NEAR(truth.airspeed_mps, s.initial.airspeed_mps, 0.01);
  EXPECT_NEAR(truth.velocity_ned_mps.z(), 0.0, 0.01);
  for (int r = 0; r < tiltrotor().rotor_count(); ++r) EXPECT_NEAR(plant.actuator_state().value[tiltrotor().tilt_index(r)], M_PI / 2, 1e-9);
}

TEST(ScenarioConfig, BadScenarioNamesTheField) {
  EXPECT_EQ(failing_field("name: t\nduration_s: 5\ninitial:\n  position_ned_m: [0, 0, -1]\n"), "seed");
  EXPECT_EQ(failing_field(kHead + "initial:\n  trim: sideways\n  position_ned_m: [0, 0, -1]\n"), "initial.trim");
  EXPECT_EQ(failing_field(kHead + "initial:\n  position_ned_m: [0, 0, 3]\n"), "initial.position_ned_m");
  EXPECT_EQ(failing_field(kHead + "initial:\n  position_ned_m: [0, 0, -1]\n  actuators:\n    rotor_nowhere: 1.0\n"),
            "initial.actuators.rotor_nowhere");
  EXPECT_EQ(failing_field(kHead + "initial:\n  position_ned_m: [0, 0, -1]\n  actuators:\n    elevator: 2.0\n"), "initial.actuators.elevator");
  const std::string initial = "initial:\n  position_ned_m: [0, 0, -1]\n";
  EXPECT_EQ(failing_field(kHead + initial + "faults:\n  - actuator: rotor_nowhere\n    kind: loss\n    efficiency: 0\n    at_time_s: 1\n"),
            "faults[0].actuator");
  EXPECT_EQ(failing_field(kHead + initial + "faults:\n  - actuator: elevator\n    kind: loss\n    efficiency: 0\n    at_time_s: 1\n"),
            "faults[0].kind");
  EXPECT_EQ(failing_field(kHead + initial + "faults:\n  - actuator: elevator\n    kind: lock\n    angle_rad: 1.2\n    at_time_s: 1\n"),
            "faults[0].angle_rad");
  EXPECT_EQ(failing_field(kHead + initial + "faults:\n  - actuator: rotor_rear_left\n    kind: loss\n    efficiency: 1.5\n    at_time_s: 1\n"),
            "faults[0].efficiency");
  EXPECT_EQ(failing_field(kHead + initial + "wind:\n  turbulence_std_mps: [1, -1, 0]\n"), "wind.turbulence_std_mps");
}

TEST(ScenarioConfig, MissingFileIsAConfigError) {
  EXPECT_THROW(load_scenario("config/sim/no_such_scenario.yaml", tiltrotor()), ConfigError);
}

std::string plant_failing_field(const std::string& yaml) {
  try {
    parse_plant_config(ConfigNode::parse(yaml, "<test plant>"), tiltrotor());
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "<no error>";
}

TEST(PlantConfigFile, BadPlantConfigNamesTheField) {
  const std::string good_contact =
      "contact:\n  gear_radius_m: 0.02\n  friction_coefficient: 0.8\n  restitution: 0\n  airframe_boxes:\n"
      "    - {size_m: [0.5, 0.2, 0.1], centre_body_m: [0, 0, 0]}\n";
  const std::string arms = "arms:\n  mass_kg: 0.15\n  inertia_kgm2: 2.0e-4\nrotor_drag_coefficient: 8e-5\n";
  EXPECT_EQ(plant_failing_field("physics_rate_hz: 1000\ncontrol_rate_hz: 300\n" + arms + good_contact), "control_rate_hz");
  EXPECT_EQ(plant_failing_field("physics_rate_hz: 1000\ncontrol_rate_hz: 250\narms:\n  mass_kg: 2.0\n  inertia_kgm2: 2.0e-4\n"
                                "rotor_drag_coefficient: 8e-5\n" + good_contact),
            "arms.mass_kg");
  EXPECT_EQ(plant_failing_field("physics_rate_hz: 1000\ncontrol_rate_hz: 250\n" + arms +
                                "contact:\n  gear_radius_m: 0.02\n  friction_coefficient: 0.8\n  restitution: 0\n  airframe_boxes:\n"
                                "    - {size_m: [0.5, 0.2, 0.4], centre_body_m: [0, 0, 0]}\n"),
            "contact.airframe_boxes[0].centre_body_m");
  EXPECT_EQ(plant_failing_field("physics_rate_hz: 1000\ncontrol_rate_hz: 250\n" + arms), "contact");
}

TEST(PlantConfigFile, ArmsTooHeavyForTheInertiaAreRefusedByThePlant) {
  // 0.8 kg at each hub 0.49 m out needs more yaw inertia (0.78 kg m^2) than the whole
  // vehicle has.
  PlantConfig heavy = plant_config();
  heavy.arm_mass_kg = 0.8;
  EXPECT_THROW(TiltrotorPlant(tiltrotor(), heavy, test::hover_at(10.0)), ConfigError);
}

}  // namespace
}  // namespace vtol::sim
