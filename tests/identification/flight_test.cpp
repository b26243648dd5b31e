// Every Table I scenario flown in-process (ClosedLoop: DART plant, sensor suite,
// controller, Ipopt allocator) in identified mode: the allocator is told only what the
// FaultIdentifier names. Each run must name the injected actuator, its kind and value
// (within the tolerance stated per scenario), within the stated delay after onset, report
// nothing before the onset and nothing else, and pass the scenario's own criteria. The
// nominal scenarios (hover legs; take-off, transitions, cruise, landing) never identify
// anything; the identified set reaches the allocator one step after the sample that named
// it. Each run prints what was identified and when.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <algorithm>
#include <optional>
#include <vector>

#include "vtol/scenario/closed_loop.hpp"
#include "vtol/sensing/signal_pairing.hpp"

namespace vtol::scenario {
namespace {

struct Expected {
  const char* scenario;
  const char* actuator;
  identification::FaultKind kind;
  double value_tolerance;  // LOSS: efficiency; LOCK: rad
  double max_delay_s;      // report time - onset
  bool feedback = true;    // false: config/sensing/no_actuator_feedback.yaml
};

void PrintTo(const Expected& e, std::ostream* os) { *os << e.scenario; }

struct Flown {
  ClosedLoopResult result;
  identification::IdentifiedFaultSet faults;
  identification::IdentifierDiagnostics diagnostics;
};

Flown fly_identified(const ScenarioSetup& setup) {
  ClosedLoop loop(setup, {FaultKnowledge::kIdentified, false, true});
  Flown f;
  f.result = loop.run();
  f.faults = loop.identifier()->faults();
  f.diagnostics = loop.identifier()->diagnostics();
  const ScenarioSummary& s = f.result.summary;
  std::printf("%s identified: passed=%d crashed=%d att=%.2f deg alt_loss=%.2f m xtrack=%.2f m final=%.2f m recovery=%s s\n",
              setup.definition.name.c_str(), s.passed, s.crashed, s.max_attitude_error_deg, s.altitude_loss_m,
              s.max_cross_track_m, s.final_position_error_m,
              s.recovery_time_s ? std::to_string(*s.recovery_time_s).c_str() : "none");
  for (int i = 0; i < f.faults.count; ++i) {
    const identification::IdentifiedFault& x = f.faults.faults[static_cast<std::size_t>(i)];
    std::printf("  identified %s %s %.4f at %.3f s, confidence %.2f\n", setup.vehicle.actuators[static_cast<std::size_t>(x.actuator)].name.c_str(),
                x.kind == identification::FaultKind::kLoss ? "loss" : "lock", x.value, x.detected_time_s, x.confidence);
  }
  for (const CriterionVerdict& v : s.verdicts) {
    if (!v.passed) std::printf("  failed %s: %.3f (bound %.3f)\n", v.criterion, v.value, v.bound);
  }
  return f;
}

// The sensor suite without any actuator feedback (config/sensing/no_actuator_feedback.yaml).
ScenarioSetup without_feedback(const std::string& scenario) {
  ScenarioDefinition d = load_scenario_definition(scenario_file_for(scenario));
  d.files.sensors = "config/sensing/no_actuator_feedback.yaml";
  return load_scenario_setup(d);
}

class IdentifiedFailure : public ::testing::TestWithParam<Expected> {};

TEST_P(IdentifiedFailure, NamesTheActuatorKindAndValueAndPasses) {
  const Expected& e = GetParam();
  const ScenarioSetup setup = e.feedback ? load_scenario_setup(scenario_file_for(e.scenario)) : without_feedback(e.scenario);
  ASSERT_EQ(setup.faults.size(), 1u);
  const ScheduledFault& truth = setup.faults.front();
  const Flown f = fly_identified(setup);

  ASSERT_EQ(f.faults.count, 1) << "exactly the injected failure, nothing else";
  const identification::IdentifiedFault& id = f.faults.faults[0];
  EXPECT_EQ(setup.vehicle.actuators[static_cast<std::size_t>(id.actuator)].name, e.actuator);
  EXPECT_EQ(truth.actuator, setup.vehicle.actuator_index(e.actuator));
  EXPECT_EQ(id.kind, e.kind);
  EXPECT_NEAR(id.value, truth.value, e.value_tolerance);
  EXPECT_GE(id.detected_time_s, truth.at_time_s) << "reported before the onset";
  EXPECT_LE(id.detected_time_s - truth.at_time_s, e.max_delay_s);
  EXPECT_GT(id.confidence, 0.0);
  EXPECT_FALSE(f.result.summary.crashed);
  EXPECT_TRUE(f.result.summary.passed) << "the scenario's own criteria";
}

// Tolerances and delays: the feedback path sees a rotor spin down and a tilt servo's
// potentiometer (tens of ms); the residual path needs its window, trigger persistence and
// fit window (~0.2 s), and its stuck angle is what the fit's first samples see of a servo
// still slewing to where it stuck: within the pipeline's 2 deg (0.035 rad).
constexpr double kTwoDegRad = 2.0 * M_PI / 180.0;
INSTANTIATE_TEST_SUITE_P(
    TableI, IdentifiedFailure,
    ::testing::Values(Expected{"hover_motor_loss", "rotor_front_right", identification::FaultKind::kLoss, 0.02, 0.06},
                      Expected{"hover_tilt_lock", "tilt_front_right", identification::FaultKind::kLock, 0.03, 0.12},
                      Expected{"cruise_motor_loss", "rotor_front_right", identification::FaultKind::kLoss, 0.02, 0.06},
                      Expected{"cruise_elevator_lock", "elevator", identification::FaultKind::kLock, kTwoDegRad, 0.25},
                      Expected{"cruise_aileron_lock", "aileron_left", identification::FaultKind::kLock, kTwoDegRad, 0.25}),
    [](const ::testing::TestParamInfo<Expected>& i) { return std::string(i.param.scenario); });

// The surfaces have no feedback either way; without rotor and tilt feedback the allocator
// linearises about where its commands have taken them (it rang, and these two failed,
// when it linearised about its previous command).
INSTANTIATE_TEST_SUITE_P(
    TableIWithoutFeedback, IdentifiedFailure,
    ::testing::Values(Expected{"cruise_elevator_lock", "elevator", identification::FaultKind::kLock, kTwoDegRad, 0.25, false},
                      Expected{"cruise_aileron_lock", "aileron_left", identification::FaultKind::kLock, kTwoDegRad, 0.25, false}),
    [](const ::testing::TestParamInfo<Expected>& i) { return std::string(i.param.scenario); });

struct Raise {
  std::string pair;
  double time_s = 0.0;
};

// The alarms raised in flight, in order; with `stop_from_s`, the flight ends at the first
// one raised at or after it.
std::vector<Raise> fly_collecting_raises(const ScenarioSetup& setup, std::optional<double> stop_from_s = std::nullopt) {
  ClosedLoop loop(setup, {FaultKnowledge::kIdentified, false, true});
  std::vector<Raise> raises;
  bool stop = false;
  while (!stop && loop.step()) {
    for (const AlarmChange& a : loop.alarm_changes()) {
      if (!a.raised) continue;
      raises.push_back({a.pair, a.time_s});
      if (stop_from_s && a.time_s >= *stop_from_s) stop = true;
    }
  }
  return raises;
}

// The first alarm raised at or after `from_s` ("" when none), and whether any came before.
struct FirstAlarm {
  std::string pair;
  double time_s = 0.0;
  bool before = false;
};

FirstAlarm fly_to_first_alarm(const ScenarioSetup& setup, double onset_s) {
  FirstAlarm first;
  for (const Raise& r : fly_collecting_raises(setup, onset_s)) {
    if (r.time_s < onset_s) {
      first.before = true;
    } else if (first.pair.empty()) {
      first.pair = r.pair;
      first.time_s = r.time_s;
    }
  }
  return first;
}

// Named in 0.17 s and recovered before tracking degrades, the aileron lock raises no alarm
// of a commanded-vs-measured pair; the actuator-to-motion pairs see the command the failed
// actuator does not follow (config/detection/tiltrotor.yaml). The cruise motor loss, named
// in 20 ms, raises none: its pitch_rate_cruise alarm (10.36 s, after the report) came from
// the tilts slewing with the demand, which wing-borne they no longer do.
TEST(DetectorsInFlight, ActuatorToMotionPairsAlarmWithinTwoSecondsOfAFailureTheyAloneSee) {
  const ScenarioSetup setup = without_feedback("cruise_aileron_lock");
  const double onset_s = setup.faults.front().at_time_s;
  const FirstAlarm first = fly_to_first_alarm(setup, onset_s);
  std::printf("cruise_aileron_lock without feedback: first alarm %s at %.2f s\n", first.pair.c_str(), first.time_s);
  EXPECT_FALSE(first.before) << "an alarm before the onset";
  ASSERT_FALSE(first.pair.empty()) << "no alarm";
  EXPECT_LE(first.time_s - onset_s, 2.0);
  EXPECT_NE(first.pair.find("_cruise"), std::string::npos) << "first alarm " << first.pair;
}

// Whether `pair` is one of the vehicle's actuator feedback pairs (sensing's names).
bool is_feedback_pair(const ScenarioSetup& setup, const std::string& pair) {
  const std::vector<std::string> names = sensing::commanded_actuators_of(setup.vehicle).feedback_names;
  return std::find(names.begin(), names.end(), pair) != names.end();
}

// The actuator-level pair (command in force vs the servo's potentiometer) sees the tilt run
// away from its command before the vehicle has moved much, and names no other actuator's
// pair first; without the potentiometer the pair has no samples and can say nothing.
TEST(DetectorsInFlight, AFeedbackPairSeesARunawayTiltServoOnlyWhereItsPositionIsMeasured) {
  const ScenarioSetup with = load_scenario_setup(scenario_file_for("hover_tilt_lock"));
  const double onset_s = with.faults.front().at_time_s;
  std::string first_feedback_pair;
  double first_feedback_s = 0.0;
  for (const Raise& r : fly_collecting_raises(with)) {
    if (!is_feedback_pair(with, r.pair)) continue;
    EXPECT_GE(r.time_s, onset_s) << r.pair << " raised before the onset";
    if (first_feedback_pair.empty()) first_feedback_pair = r.pair, first_feedback_s = r.time_s;
  }
  std::printf("hover_tilt_lock with feedback: first feedback-pair alarm %s at %.2f s\n", first_feedback_pair.c_str(), first_feedback_s);
  EXPECT_EQ(first_feedback_pair, "tilt_front_right_fb");
  EXPECT_LE(first_feedback_s - onset_s, 2.0);

  const ScenarioSetup without = without_feedback("hover_tilt_lock");
  for (const Raise& r : fly_collecting_raises(without)) {
    EXPECT_FALSE(is_feedback_pair(without, r.pair)) << r.pair << " at " << r.time_s << " s without any actuator feedback";
  }
}

// Without the potentiometer the tilt's runaway still turns its rotor's thrust forward, which
// the accelerometer measures and the tilt commands do not explain: a force pair (config/
// detection/tiltrotor.yaml, scored only in a hover at rest) alarms within the 2 s, and
// nothing alarms before the onset. (Whether a body-rate pair is quicker depends on how the
// attitude loop meets the disturbance: with the controller's attitude filter pitch_rate
// raises at 5.66 s, before it force_z_hover led.)
TEST(DetectorsInFlight, AForcePairSeesARunawayTiltServoWithoutItsFeedback) {
  const ScenarioSetup setup = without_feedback("hover_tilt_lock");
  const double onset_s = setup.faults.front().at_time_s;
  std::string force_pair;
  double force_s = 0.0;
  for (const Raise& r : fly_collecting_raises(setup)) {
    EXPECT_GE(r.time_s, onset_s) << r.pair << " raised before the onset";
    if (force_pair.empty() && r.pair.rfind("force_", 0) == 0) force_pair = r.pair, force_s = r.time_s;
  }
  std::printf("hover_tilt_lock without feedback: first force-pair alarm %s at %.2f s\n", force_pair.c_str(), force_s);
  ASSERT_FALSE(force_pair.empty()) << "no force pair alarmed";
  EXPECT_LE(force_s - onset_s, 2.0);
}

TEST(IdentifiedKnowledge, ReachesTheAllocatorOneStepAfterItsSample) {
  // As a vtol-identifier's FaultReport k does in lockstep: what sample k shows is
  // allocated with from step k+1 on, never earlier.
  ScenarioDefinition d = load_scenario_definition(scenario_file_for("hover_motor_loss"));
  d.duration_s = 5.5;
  const ScenarioSetup setup = load_scenario_setup(d);
  ClosedLoop loop(setup, {FaultKnowledge::kIdentified, true, true});
  loop.run();
  ASSERT_EQ(loop.identifier()->faults().count, 1);
  const double detected_s = loop.identifier()->faults().faults[0].detected_time_s;
  int first_known = -1;
  for (std::size_t k = 0; k < loop.trace().size(); ++k) {
    if (loop.trace()[k].known_faults > 0) {
      first_known = static_cast<int>(k);
      break;
    }
  }
  ASSERT_GT(first_known, 0);
  EXPECT_NEAR(loop.trace()[static_cast<std::size_t>(first_known)].time_s, detected_s + setup.controller.dt_s, 1e-9);
  EXPECT_EQ(loop.fault_set().count, 1);
  EXPECT_EQ(loop.fault_set().faults[0].kind, allocation::FaultKind::kLoss);
}


TEST(WithoutFeedback, MotorLostInCruiseIsNamedByTheWrenchResidual) {
  // No ESC telemetry: the rotors are candidates of the residual fit like the surfaces.
  const ScenarioSetup setup = without_feedback("cruise_motor_loss");
  const ScheduledFault& truth = setup.faults.front();
  const Flown f = fly_identified(setup);
  ASSERT_EQ(f.faults.count, 1);
  const identification::IdentifiedFault& id = f.faults.faults[0];
  EXPECT_EQ(id.actuator, truth.actuator);
  EXPECT_EQ(id.kind, identification::FaultKind::kLoss);
  EXPECT_DOUBLE_EQ(id.value, 0.0);
  // Named by the residual (a detector alarm may corroborate it: its bit may join).
  EXPECT_EQ(id.evidence & ~kEvidenceDetectorAlarm, kEvidenceWrenchResidual) << evidence_text(id.evidence);
  EXPECT_GE(id.detected_time_s, truth.at_time_s);
  EXPECT_LE(id.detected_time_s - truth.at_time_s, 0.25);
  EXPECT_TRUE(f.result.summary.passed);
}

TEST(WithoutFeedback, NominalMissionIdentifiesNothing) {
  // Twelve residual candidates through take-off, transitions, cruise and landing.
  const Flown f = fly_identified(without_feedback("mission_nominal"));
  EXPECT_EQ(f.faults.count, 0);
  EXPECT_TRUE(f.result.summary.passed);
}

// The cruise mission (cruise leg, back-transition, hover) without a failure, across a
// gusty crosswind: the coverage matrix's gusty cruise (tools/matrix.sh --wind) at 3 m/s
// across the track, turbulence, a 4 m/s side gust at 13 s.
ScenarioSetup gusty_crosswind_cruise_without_failure(double crosswind_mps) {
  ScenarioSetup setup = without_feedback("cruise_motor_loss");
  setup.faults.clear();
  setup.sim.faults.clear();
  sim::WindConfig& wind = setup.sim.wind;
  wind.mean_ned_mps = Eigen::Vector3d(0.0, -crosswind_mps, 0.0);
  wind.turbulence_std_mps = Eigen::Vector3d(0.5, 0.5, 0.2);
  wind.turbulence_time_constant_s = 2.0;
  wind.gusts = {sim::DiscreteGust{13.0, 2.0, Eigen::Vector3d(0.0, 4.0, 0.0)}};
  return setup;
}

TEST(WithoutFeedback, AGustyCrosswindCruiseIdentifiesNothing) {
  // The vehicle crabs into the wind; the airframe estimate's flow is the GNSS velocity less
  // the wind the identifier learns. Taking the GNSS velocity for the flow instead, the
  // crab reads as sideslip (9.5 deg at 3 m/s, 15.5 at 5) and a healthy rudder is named
  // stuck. Since the flow takes its vertical part from the GNSS vertical speed (2026-12-24)
  // the one fit the 3 m/s crab still starts is dropped, so the check that the learned wind
  // is what keeps the identifier quiet flies 5 m/s.
  for (const double crosswind_mps : {3.0, 5.0}) {
    SCOPED_TRACE(crosswind_mps);
    const Flown f = fly_identified(gusty_crosswind_cruise_without_failure(crosswind_mps));
    EXPECT_EQ(f.faults.count, 0);
    EXPECT_FALSE(f.result.summary.crashed);
  }
  ScenarioSetup setup = gusty_crosswind_cruise_without_failure(5.0);
  setup.identification.residual.wind_time_constant_s = 0.0;
  const Flown unlearned = fly_identified(setup);
  EXPECT_GE(unlearned.faults.count, 1) << "without the learned wind the crab is no false report: the test proves nothing";
}

class NominalFlight : public ::testing::TestWithParam<std::string> {};

TEST_P(NominalFlight, IdentifiesNothing) {
  const ScenarioSetup setup = load_scenario_setup(scenario_file_for(GetParam()));
  ASSERT_TRUE(setup.faults.empty());
  const Flown f = fly_identified(setup);
  EXPECT_EQ(f.faults.count, 0);
  EXPECT_EQ(f.diagnostics.rejected_samples, 0u);
  EXPECT_TRUE(f.result.summary.passed);
}

INSTANTIATE_TEST_SUITE_P(Nominal, NominalFlight, ::testing::Values("hover_nominal", "hover_nominal_gusty", "mission_nominal"));

}  // namespace
}  // namespace vtol::scenario
