// Scenario files: every repository scenario loads and agrees with its sim file; a bad field
// is a ConfigError that names it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenario_test_support.hpp"
#include "vtol/scenario/fault_schedule.hpp"
#include "vtol/scenario/scenario_definition.hpp"

namespace vtol::scenario::test {
namespace {

const std::vector<std::string> kScenarios = {"hover_nominal",       "hover_nominal_gusty", "mission_nominal",
                                             "hover_tilt_lock",     "hover_motor_loss",    "cruise_motor_loss",
                                             "cruise_elevator_lock", "cruise_aileron_lock"};

TEST(ScenarioDefinitions, EveryRepositoryScenarioLoadsAndAgreesWithItsSimFile) {
  for (const std::string& name : kScenarios) {
    SCOPED_TRACE(name);
    const ScenarioDefinition d = load_scenario_definition(scenario_file_for(name));
    EXPECT_EQ(d.name, name);
    EXPECT_FALSE(d.description.empty());
    EXPECT_GT(d.run_duration_s(), 5.0);
    const FaultSchedule faults = read_fault_schedule(d.sim_file, tiltrotor());
    const bool nominal = name.find("nominal") != std::string::npos;
    EXPECT_EQ(faults.empty(), nominal);
    if (!nominal) {
      // The failure happens within the run, and a recovery window (if any) after it.
      EXPECT_LT(faults.front().at_time_s, d.run_duration_s());
      if (d.criteria.recovery_window_end_s) {
        EXPECT_GT(*d.criteria.recovery_window_end_s, faults.front().at_time_s);
      }
    }
    const bool hover_start = name.rfind("hover", 0) == 0, cruise_start = name.rfind("cruise", 0) == 0;
    const StartRegime expected_start = hover_start    ? StartRegime::kHover
                                       : cruise_start ? StartRegime::kCruise
                                                      : StartRegime::kOnGround;  // mission_nominal
    EXPECT_EQ(d.start, expected_start);
  }
}

TEST(ScenarioDefinitions, TheKnownFailureIsTheSimFilesInjectedFault) {
  struct Expected {
    const char* scenario;
    const char* actuator;
    plant::FaultKind kind;
    double value;
    double at_time_s;
  };
  const Expected expected[] = {
      {"hover_tilt_lock", "tilt_front_right", plant::FaultKind::kLock, 1.047, 5.0},
      {"hover_motor_loss", "rotor_front_right", plant::FaultKind::kLoss, 0.0, 5.0},
      {"cruise_motor_loss", "rotor_front_right", plant::FaultKind::kLoss, 0.0, 10.0},
      {"cruise_elevator_lock", "elevator", plant::FaultKind::kLock, 0.105, 10.0},
      {"cruise_aileron_lock", "aileron_left", plant::FaultKind::kLock, 0.262, 10.0},
  };
  for (const Expected& e : expected) {
    SCOPED_TRACE(e.scenario);
    const ScenarioDefinition d = load_scenario_definition(scenario_file_for(e.scenario));
    const FaultSchedule faults = read_fault_schedule(d.sim_file, tiltrotor());
    ASSERT_EQ(faults.size(), 1u);
    EXPECT_EQ(faults[0].actuator_name, e.actuator);
    EXPECT_EQ(faults[0].actuator, tiltrotor().actuator_index(e.actuator));
    EXPECT_EQ(faults[0].kind, e.kind);
    EXPECT_DOUBLE_EQ(faults[0].value, e.value);
    EXPECT_DOUBLE_EQ(faults[0].at_time_s, e.at_time_s);
  }
}

TEST(FaultSchedule, AFaultIsKnownFromItsOnsetStep) {
  const FaultSchedule faults = read_fault_schedule("config/sim/motor_lost_hover.yaml", tiltrotor());
  constexpr double kDt = 0.004;
  EXPECT_EQ(known_fault_count(faults, 5.0 - kDt, kDt), 0);
  EXPECT_EQ(known_fault_count(faults, 1250 * kDt, kDt), 1);  // t = k dt as the loop computes it
  EXPECT_EQ(known_fault_count(faults, 20.0, kDt), 1);
  EXPECT_DOUBLE_EQ(first_fault_time_s(faults), 5.0);
  EXPECT_TRUE(std::isnan(first_fault_time_s(read_fault_schedule("config/sim/hover.yaml", tiltrotor()))));
}

const char* const kGood = R"(
name: t
description: test scenario
sim: config/sim/motor_lost_hover.yaml
mission:
  acceptance_radius_m: 1.0
  cruise_acceptance_radius_m: 20.0
  waypoints:
    - {action: hover, position_ned_m: [0, 0, -10], hold_s: 5}
criteria:
  max_attitude_error_deg: 20
  max_altitude_loss_m: 2
  max_cross_track_m: 2
  max_final_position_error_m: 1
)";

std::string with(const std::string& from, const std::string& to) {
  std::string text = kGood;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ScenarioDefinitions, TheGoodTestFileLoads) {
  const ScenarioDefinition d = parse_scenario_definition(ConfigNode::parse(kGood, "<test>"));
  EXPECT_EQ(d.start, StartRegime::kHover);
  EXPECT_DOUBLE_EQ(d.run_duration_s(), 20.0);  // the sim file's own duration
  EXPECT_TRUE(d.criteria.require_mission_complete);
  EXPECT_FALSE(d.criteria.max_recovery_time_s.has_value());
  EXPECT_DOUBLE_EQ(d.criteria.command_quality.pre_failure_start_s, 1.0);
  for (const GroupQualityBounds& b : d.criteria.command_quality.groups) EXPECT_FALSE(b.max_tv_ratio.has_value());
}

TEST(ScenarioDefinitions, CommandQualityBoundsAreReadByGroup) {
  const std::string text = with("max_final_position_error_m: 1",
                                "max_final_position_error_m: 1\n  command_quality:\n    pre_failure_start_s: 2.0\n"
                                "    surfaces: {max_tv_ratio: 3.0, max_on_limit_fraction: 0.05}");
  const CommandQualityCriteria q = parse_scenario_definition(ConfigNode::parse(text, "<test>")).criteria.command_quality;
  EXPECT_DOUBLE_EQ(q.pre_failure_start_s, 2.0);
  const GroupQualityBounds& surfaces = q.groups[static_cast<int>(ActuatorGroup::kSurfaces)];
  EXPECT_DOUBLE_EQ(*surfaces.max_tv_ratio, 3.0);
  EXPECT_DOUBLE_EQ(*surfaces.max_on_limit_fraction, 0.05);
  EXPECT_FALSE(surfaces.max_spread.has_value());
  EXPECT_FALSE(q.groups[static_cast<int>(ActuatorGroup::kRotors)].max_tv_ratio.has_value());
}

struct BadCase {
  const char* what;
  std::string text;
  const char* field;
};

class BadScenarioFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScenarioFile, IsAConfigErrorNamingTheField) {
  try {
    parse_scenario_definition(ConfigNode::parse(GetParam().text, "<test>"));
    FAIL() << "accepted: " << GetParam().what;
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), GetParam().field) << e.what();
    EXPECT_EQ(e.file(), "<test>");
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenario, BadScenarioFile,
    ::testing::Values(
        BadCase{"no name", with("name: t\n", ""), "name"},
        BadCase{"unknown top-level key", with("name: t\n", "name: t\nknowledge: known\n"), "knowledge"},
        BadCase{"missing sim file", with("config/sim/motor_lost_hover.yaml", "config/sim/no_such.yaml"), "sim"},
        BadCase{"missing criterion", with("  max_cross_track_m: 2\n", ""), "criteria.max_cross_track_m"},
        BadCase{"negative bound", with("max_altitude_loss_m: 2", "max_altitude_loss_m: -2"), "criteria.max_altitude_loss_m"},
        BadCase{"misspelt criterion", with("max_attitude_error_deg: 20", "max_attitude_error_deg: 20\n  max_atitude_error: 3"),
                "criteria.max_atitude_error"},
        BadCase{"recovery bound not positive", with("max_final_position_error_m: 1", "max_final_position_error_m: 1\n  max_recovery_time_s: 0"),
                "criteria.max_recovery_time_s"},
        BadCase{"unknown quality group", with("max_final_position_error_m: 1", "max_final_position_error_m: 1\n  command_quality:\n    servos: {max_tv_ratio: 3}"),
                "criteria.command_quality.servos"},
        BadCase{"misspelt quality bound", with("max_final_position_error_m: 1", "max_final_position_error_m: 1\n  command_quality:\n    surfaces: {max_tv_ratoi: 3}"),
                "criteria.command_quality.surfaces.max_tv_ratoi"},
        BadCase{"limit share above one", with("max_final_position_error_m: 1", "max_final_position_error_m: 1\n  command_quality:\n    tilts: {max_on_limit_fraction: 1.5}"),
                "criteria.command_quality.tilts.max_on_limit_fraction"},
        BadCase{"override names a missing file", with("mission:", "files:\n  controller: config/control/nope.yaml\nmission:"),
                "files.controller"},
        BadCase{"unknown override", with("mission:", "files:\n  detector: config/detection/tiltrotor.yaml\nmission:"), "files.detector"},
        BadCase{"duration not positive", with("mission:", "duration_s: 0\nmission:"), "duration_s"},
        BadCase{"unknown waypoint action", with("action: hover", "action: hoover"), "mission.waypoints[0].action"},
        BadCase{"take-off from a hover start", with("action: hover", "action: takeoff"), "mission"},
        BadCase{"cruise from a hover start",
                with("    - {action: hover, position_ned_m: [0, 0, -10], hold_s: 5}",
                     "    - {action: back_transition, position_ned_m: [50, 0, -10]}"),
                "mission"}),
    [](const ::testing::TestParamInfo<BadCase>& param_info) {
      std::string name = param_info.param.what;
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name;
    });

}  // namespace
}  // namespace vtol::scenario::test
