// The scenarios flown in one process (ClosedLoop: DART plant, sensor suite, controller,
// Ipopt allocator), as the processes fly them over DDS: in "known" mode every scenario
// passes its own criteria; in "unaware" mode the motor failures crash or fall far, and
// the three lock failures do what docs/SCENARIOS.md reports. Each run prints its summary.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "scenario_test_support.hpp"
#include "vtol/scenario/closed_loop.hpp"
#include "vtol/sim/scenario.hpp"

namespace vtol::scenario::test {
namespace {

void print(const std::string& name, FaultKnowledge knowledge, const ScenarioSummary& s) {
  std::printf("%s %s: passed=%d crashed=%d att=%.2f deg alt_loss=%.2f m xtrack=%.2f m final=%.2f m recovery=%s s mission=%d/%d\n",
              name.c_str(), to_string(knowledge), s.passed, s.crashed, s.max_attitude_error_deg, s.altitude_loss_m,
              s.max_cross_track_m, s.final_position_error_m,
              s.recovery_time_s ? std::to_string(*s.recovery_time_s).c_str() : "none", s.waypoints_reached, s.waypoint_count);
  for (const CriterionVerdict& v : s.verdicts) {
    if (!v.passed) std::printf("  failed %s: %.3f (bound %.3f)\n", v.criterion, v.value, v.bound);
  }
}

ScenarioSummary fly(const std::string& name, FaultKnowledge knowledge) {
  const ClosedLoopResult r = fly_scenario(scenario_file_for(name), knowledge);
  print(name, knowledge, r.summary);
  return r.summary;
}

TEST(FaultSchedule, IsWhatThePlantInjects) {
  // Every sim file with faults: the knowledge a "known" run hands the allocator is the
  // plant's own schedule, read by the plant's own reader.
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator("config/sim")) {
    if (entry.path().extension() != ".yaml" || entry.path().filename() == "plant.yaml") continue;
    const sim::Scenario plant_view = sim::load_scenario(entry.path().string(), tiltrotor());
    const FaultSchedule known = read_fault_schedule(entry.path().string(), tiltrotor());
    SCOPED_TRACE(entry.path().string());
    ASSERT_EQ(known.size(), plant_view.faults.size());
    for (std::size_t i = 0; i < known.size(); ++i) {
      EXPECT_EQ(known[i].actuator, plant_view.faults[i].actuator);
      EXPECT_EQ(known[i].kind, plant_view.faults[i].kind);
      EXPECT_DOUBLE_EQ(known[i].value, plant_view.faults[i].value);
      EXPECT_DOUBLE_EQ(known[i].at_time_s, plant_view.faults[i].at_time_s);
    }
    files += known.empty() ? 0 : 1;
  }
  EXPECT_GE(files, 5);  // the five Table I failures at least
}

TEST(ClosedLoop, IsDeterministic) {
  // The same scenario twice, through the motor loss at 5 s: bit-identical traces (the
  // allocator's budget runs on a frozen clock, so machine load changes nothing).
  ScenarioDefinition d = load_scenario_definition(scenario_file_for("hover_motor_loss"));
  d.duration_s = 6.0;
  const ScenarioSetup setup = load_scenario_setup(d);
  ClosedLoop first(setup, {FaultKnowledge::kKnown, true, true});
  ClosedLoop second(setup, {FaultKnowledge::kKnown, true, true});
  first.run();
  second.run();
  ASSERT_EQ(first.trace().size(), 1500u);
  ASSERT_EQ(second.trace().size(), first.trace().size());
  for (std::size_t k = 0; k < first.trace().size(); ++k) {
    const TraceRow& a = first.trace()[k];
    const TraceRow& b = second.trace()[k];
    ASSERT_EQ(a.command, b.command) << "step " << k;
    ASSERT_EQ(a.truth.position_ned_m, b.truth.position_ned_m) << "step " << k;
    ASSERT_EQ(a.truth.attitude_body_to_ned.coeffs(), b.truth.attitude_body_to_ned.coeffs()) << "step " << k;
  }
  // The fault reached the allocator at its onset step and nowhere earlier.
  EXPECT_EQ(first.trace()[1249].known_faults, 0);
  EXPECT_EQ(first.trace()[1250].known_faults, 1);
  EXPECT_DOUBLE_EQ(first.trace()[1250].time_s, 5.0);
}

TEST(ClosedLoop, FliesTheDetectorBankOnSensingsFrames) {
  // The detectors of files.detection watch the loop as the detector processes watch the
  // SignalFrame topic: quiet in the hover before the motor loss at 5 s, an alarm within
  // 2 s after it (identified mode: the processes' roll_rate pair alarms at 5.22 s,
  // docs/SCENARIOS.md; told at once, known mode compensates before any pair sees it).
  ScenarioDefinition d = load_scenario_definition(scenario_file_for("hover_motor_loss"));
  d.duration_s = 8.0;
  const ScenarioSetup setup = load_scenario_setup(d);
  ClosedLoop loop(setup, {FaultKnowledge::kIdentified, false, true});
  std::vector<AlarmChange> raised;
  while (loop.step()) {
    for (const AlarmChange& a : loop.alarm_changes()) {
      if (a.raised) raised.push_back(a);
    }
  }
  ASSERT_FALSE(raised.empty()) << "no pair alarmed after the motor loss";
  EXPECT_GE(raised.front().time_s, 5.0) << raised.front().pair << " alarmed before the onset";
  EXPECT_LE(raised.front().time_s, 7.0) << raised.front().pair;
  // Without detectors nothing is reported.
  ClosedLoopOptions quiet{FaultKnowledge::kKnown, false, true};
  quiet.detectors = false;
  ClosedLoop blind(setup, quiet);
  bool any = false;
  while (blind.step()) any = any || !blind.alarm_changes().empty();
  EXPECT_FALSE(any);
}

class KnownFailure : public ::testing::TestWithParam<std::string> {};

TEST_P(KnownFailure, FliesWithinItsCriteria) {
  const ScenarioSummary s = fly(GetParam(), FaultKnowledge::kKnown);
  EXPECT_FALSE(s.crashed);
  EXPECT_TRUE(s.mission_complete);
  for (const CriterionVerdict& v : s.verdicts) EXPECT_TRUE(v.passed) << v.criterion << " = " << v.value << " (bound " << v.bound << ")";
  EXPECT_TRUE(s.passed);
}

INSTANTIATE_TEST_SUITE_P(Scenario, KnownFailure,
                         ::testing::Values("hover_nominal", "hover_nominal_gusty", "mission_nominal", "hover_tilt_lock",
                                           "hover_motor_loss", "cruise_motor_loss", "cruise_elevator_lock",
                                           "cruise_aileron_lock"));

TEST(UnawareFailure, AMotorLostInHoverCrashes) {
  // The allocator keeps commanding the stopped motor and never tilts the others against
  // the unbalanced yaw torque: the paper's comparison.
  const ScenarioSummary s = fly("hover_motor_loss", FaultKnowledge::kUnaware);
  EXPECT_TRUE(s.crashed);
  EXPECT_FALSE(s.passed);
  EXPECT_LT(s.crash_time_s, 10.0);  // within 5 s of the failure
}

TEST(UnawareFailure, AMotorLostInCruiseFallsWhenTheRotorsMustCarryTheVehicle) {
  // Wing-borne, the lost motor is only a quarter of the cruise thrust and the vehicle flies
  // on; at the back-transition the rotors must lift it and, unaware, it falls tens of
  // metres far off its path or crashes. Which of the two is chaotic: small changes elsewhere
  // have flipped it (a crash at 79-81 deg; a 35 m fall 78 m off the line at 21 deg).
  const ScenarioSummary s = fly("cruise_motor_loss", FaultKnowledge::kUnaware);
  EXPECT_TRUE(s.crashed || (s.altitude_loss_m > 20.0 && s.max_cross_track_m > 20.0));
  EXPECT_GT(s.max_attitude_error_deg, 15.0);  // the scenario's bound
  EXPECT_FALSE(s.passed);
  EXPECT_FALSE(s.mission_complete);
}

TEST(UnawareFailure, ALockedTiltInHoverIsAbsorbedByTheFeedbackLoops) {
  // The other three rotors and the rate integrators make up for the 60 deg tilt even
  // without knowing it: no crash, and the mission flies on.
  const ScenarioSummary s = fly("hover_tilt_lock", FaultKnowledge::kUnaware);
  EXPECT_FALSE(s.crashed);
  EXPECT_TRUE(s.mission_complete);
}

TEST(UnawareFailure, ALockedElevatorIsTakenOverOnceItsCommandRunsToTheStop) {
  // The allocator keeps commanding the stuck elevator, the pitch integrator runs its command
  // to the stop, and the saturated pitch moment releases the wing-borne tilts
  // (unmet_moment_change_weight_cap): they take the pitch trim and, held there, the loops
  // settle (1.1-1.3 s and 9.7-10.3 deg over five sensor seeds; 1.9-2.3 s and 23-25 deg
  // before the energy loop's pitch setpoint was slewed). Before the tilts were held
  // wing-borne they slewed with every step of the demand and the pitch oscillated to the end.
  const ScenarioSummary s = fly("cruise_elevator_lock", FaultKnowledge::kUnaware);
  EXPECT_FALSE(s.crashed);
  EXPECT_TRUE(s.recovery_time_s.has_value());
  EXPECT_TRUE(s.passed);
}

TEST(UnawareFailure, ALockedAileronTurnsTheVehicleOffItsLine) {
  // The stuck aileron's roll moment is not cancelled: the vehicle banks ~30-45 deg and
  // circles away from the line (known: a steady 3 m offset).
  const ScenarioSummary s = fly("cruise_aileron_lock", FaultKnowledge::kUnaware);
  EXPECT_FALSE(s.crashed);
  EXPECT_GT(s.max_cross_track_m, 50.0);
  EXPECT_FALSE(s.passed);
}

}  // namespace
}  // namespace vtol::scenario::test
