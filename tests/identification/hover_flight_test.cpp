// Identification without actuator feedback in hover (config/sensing/no_actuator_feedback.yaml:
// no ESC speeds, no tilt potentiometers), flown in-process (ClosedLoop: DART plant, sensor
// suite, controller, Ipopt allocator) in identified mode. The rotor-borne wrench residual
// must name a lost or weakened rotor and a stuck tilt of either sign with its value, in time
// for the allocator to recover the flight, and name nothing in nominal hover, still or
// gusty, over several sensor seeds. Each run prints what was identified and the nominal
// residual's spread per axis against the configured scales.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "vtol/scenario/closed_loop.hpp"

namespace vtol::scenario {
namespace {

namespace fs = std::filesystem;

fs::path repository_root() { return fs::path(scenario_file_for("hover_nominal")).parent_path().parent_path().parent_path(); }

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path scratch(const std::string& name, const std::string& text) {
  // One directory per process: ctest runs the cases in parallel processes, which write the
  // same files (the same sensor seed, the same sim text), and a reader saw one truncated by
  // another ("expected a map", seen once in CI).
  const fs::path dir = fs::temp_directory_path() / ("vtol_identification_hover_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

// The no-feedback sensor suite with another seed.
std::string sensors_with_seed(int seed) {
  std::string t = text_of(repository_root() / "config/sensing/no_actuator_feedback.yaml");
  const std::size_t at = t.find("seed: 42");
  EXPECT_NE(at, std::string::npos);
  t.replace(at, 8, "seed: " + std::to_string(seed));
  return scratch("sensors_" + std::to_string(seed) + ".yaml", t).string();
}

struct Flight {
  std::string scenario;         // config/scenarios/<name>.yaml: mission, bounds
  std::string sim;              // config/sim/<name>.yaml (wind, start), "" = the scenario's
  std::string fault;            // a sim file `faults:` entry, "" = the sim file's own
  int sensor_seed = 42;
  int plant_seed = 0;           // the sim file's `seed:` (its wind, its plant noise), 0 = its own
};

ScenarioSetup setup_of(const Flight& f) {
  ScenarioDefinition d = load_scenario_definition(scenario_file_for(f.scenario));
  if (!f.sim.empty() || !f.fault.empty() || f.plant_seed != 0) {
    std::string sim = text_of(f.sim.empty() ? fs::path(d.sim_file) : repository_root() / ("config/sim/" + f.sim + ".yaml"));
    if (!f.fault.empty()) {
      const std::size_t at = sim.find("\nfaults:");
      if (at != std::string::npos) sim.erase(at + 1);
      sim += "\nfaults:\n" + f.fault;
    }
    if (f.plant_seed != 0) {
      const std::size_t at = sim.find("\nseed: ");
      EXPECT_NE(at, std::string::npos) << "the sim file names no seed";
      if (at != std::string::npos) sim.replace(at, sim.find('\n', at + 1) - at, "\nseed: " + std::to_string(f.plant_seed));
    }
    d.sim_file = scratch(f.scenario + "_" + std::to_string(std::hash<std::string>()(sim)) + ".yaml", sim).string();
  }
  d.files.sensors = sensors_with_seed(f.sensor_seed);
  return load_scenario_setup(d);
}

struct Flown {
  ClosedLoopResult result;
  identification::IdentifiedFaultSet faults;
  identification::IdentifierDiagnostics diagnostics;
  Eigen::Matrix<double, 6, 1> residual_rms = Eigen::Matrix<double, 6, 1>::Zero();  // hover path, nominal part
  double max_change_norm = 0.0;
  int hover_samples = 0;  // steps the rotor-borne path ran (window full)
  double first_report_s = -1.0;
  double first_report_value = 0.0;
  std::string followed;  // the reported value every 0.1 s after the first report
};

Flown fly(const ScenarioSetup& setup) {
  ClosedLoop loop(setup, {FaultKnowledge::kIdentified, false, true});
  Flown f;
  const double onset_s = setup.faults.empty() ? 1e9 : setup.faults.front().at_time_s;
  Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero(), sq = sum;
  int n = 0;
  while (loop.step()) {
    const identification::FaultIdentifier& id = *loop.identifier();
    if (f.first_report_s < 0.0 && id.faults().count > 0) {
      f.first_report_s = id.faults().faults[0].detected_time_s;
      f.first_report_value = id.faults().faults[0].value;
    }
    const double since_s = loop.time_s() - f.first_report_s;
    if (f.first_report_s >= 0.0 && since_s < 1.05 && std::abs(since_s * 10.0 - std::round(since_s * 10.0)) < 0.01) {
      char text[32];
      std::snprintf(text, sizeof text, " %.3f", id.faults().faults[0].value);
      f.followed += text;
    }
    if (!id.diagnostics().hover_active) continue;
    ++f.hover_samples;
    if (loop.time_s() >= onset_s) continue;
    const identification::Wrench& r = id.residual();
    sum += r;
    sq += r.cwiseProduct(r);
    ++n;
    f.max_change_norm = std::max(f.max_change_norm, id.diagnostics().change_norm);
  }
  f.result = loop.result();
  f.faults = loop.identifier()->faults();
  f.diagnostics = loop.identifier()->diagnostics();
  if (n > 1) f.residual_rms = (sq / n - (sum / n).cwiseProduct(sum / n)).cwiseMax(0.0).cwiseSqrt();
  const ScenarioSummary& s = f.result.summary;
  std::printf("%s: passed=%d crashed=%d att=%.2f deg alt_loss=%.2f m final=%.2f m; %d triggers, %d dropped\n",
              setup.definition.name.c_str(), s.passed, s.crashed, s.max_attitude_error_deg, s.altitude_loss_m,
              s.final_position_error_m, f.diagnostics.triggers, f.diagnostics.dropped_fits);
  std::printf("  hover residual spread before onset (%d samples): %.3f %.3f %.3f N, %.3f %.3f %.3f N m; max change norm %.2f\n", n,
              f.residual_rms[0], f.residual_rms[1], f.residual_rms[2], f.residual_rms[3], f.residual_rms[4], f.residual_rms[5],
              f.max_change_norm);
  for (int i = 0; i < f.faults.count; ++i) {
    const identification::IdentifiedFault& x = f.faults.faults[static_cast<std::size_t>(i)];
    std::printf("  identified %s %s %.4f at %.3f s (first value %.4f), confidence %.2f\n",
                setup.vehicle.actuators[static_cast<std::size_t>(x.actuator)].name.c_str(),
                x.kind == identification::FaultKind::kLoss ? "loss" : "lock", x.value, x.detected_time_s, f.first_report_value,
                x.confidence);
  }
  if (!f.followed.empty()) std::printf("  value every 0.1 s from the first report:%s\n", f.followed.c_str());
  for (const CriterionVerdict& v : s.verdicts) {
    if (!v.passed) std::printf("  failed %s: %.3f (bound %.3f)\n", v.criterion, v.value, v.bound);
  }
  return f;
}

struct Failure {
  const char* label;
  Flight flight;
  double value_tolerance;   // efficiency, or rad
  double max_delay_s;       // first report - onset
  bool must_pass;           // the scenario's own bounds (recovered)
};

void PrintTo(const Failure& f, std::ostream* os) { *os << f.label; }

class HoverWithoutFeedback : public ::testing::TestWithParam<Failure> {};

TEST_P(HoverWithoutFeedback, NamesTheActuatorKindAndValue) {
  const Failure& e = GetParam();
  const ScenarioSetup setup = setup_of(e.flight);
  ASSERT_EQ(setup.faults.size(), 1u);
  const ScheduledFault& truth = setup.faults.front();
  const Flown f = fly(setup);
  ASSERT_EQ(f.faults.count, 1) << "exactly the injected failure, nothing else";
  const identification::IdentifiedFault& id = f.faults.faults[0];
  EXPECT_EQ(id.actuator, truth.actuator);
  const bool rotor = setup.vehicle.actuators[static_cast<std::size_t>(truth.actuator)].kind == vehicle::ActuatorKind::kRotorThrust;
  EXPECT_EQ(id.kind, rotor ? identification::FaultKind::kLoss : identification::FaultKind::kLock);
  // Named by the residual (a detector alarm may corroborate it: its bit may join).
  EXPECT_EQ(id.evidence & ~kEvidenceDetectorAlarm, kEvidenceWrenchResidual) << evidence_text(id.evidence);
  EXPECT_NEAR(id.value, truth.value, e.value_tolerance) << "the final value";
  EXPECT_GE(id.detected_time_s, truth.at_time_s) << "reported before the onset";
  EXPECT_LE(id.detected_time_s - truth.at_time_s, e.max_delay_s);
  EXPECT_FALSE(f.result.summary.crashed);
  if (e.must_pass) {
    EXPECT_TRUE(f.result.summary.passed) << "the scenario's own criteria";
  }
}

// Table I's two hover failures as the repository flies them, and others: another rotor,
// half lost, in wind; tilts stuck on the other side of vertical, other seeds. Values within
// the matrix's bounds (0.1 efficiency, 2 deg); a lost rotor kills the hover within about
// 0.1 s unrecovered, a stuck tilt leaves time. The recovery is required where the flight
// passes its bounds: the stuck tilts at 0.6 rad and -0.2 rad in wind are named right but
// fly 17-19 deg of attitude error against 15 (known 8 deg; the allocator is told a servo
// still slewing, docs/IDENTIFICATION.md).
INSTANTIATE_TEST_SUITE_P(
    Hover, HoverWithoutFeedback,
    ::testing::Values(
        Failure{"TableI_motor_loss", {"hover_motor_loss", "", "", 42}, 0.1, 0.06, true},
        Failure{"TableI_tilt_lock", {"hover_tilt_lock", "", "", 42}, 0.035, 0.2, true},
        Failure{"rear_left_half_lost_gusty_seed7",
                {"hover_motor_loss", "gusty_hover", "  - {actuator: rotor_rear_left, kind: loss, efficiency: 0.5, at_time_s: 6.3}\n", 7},
                0.1, 0.1, false},
        Failure{"front_left_lost_seed99",
                {"hover_motor_loss", "", "  - {actuator: rotor_front_left, kind: loss, efficiency: 0.0, at_time_s: 5.5}\n", 99},
                0.1, 0.06, true},
        Failure{"rear_right_tilt_back_gusty_seed5",
                {"hover_tilt_lock", "gusty_hover", "  - {actuator: tilt_rear_right, kind: lock, angle_rad: -0.2, at_time_s: 6.1}\n", 5},
                0.035, 0.3, false},
        // The allocator shuts the stuck tilt's rotor off 0.4 s after the onset: the angle is
        // then unseen, and the follow must keep what it saw (it ran on to the stop, 1.73 rad,
        // and the flight crashed at 7.1 s).
        Failure{"front_right_tilt_forward_rotor_shut_off",
                {"hover_tilt_lock", "", "  - {actuator: tilt_front_right, kind: lock, angle_rad: 0.7853, at_time_s: 5.0}\n", 42},
                0.035, 0.2, true},
        // The same with other seeds: the rotor is idle longer than the follow's settling time,
        // and the servo goes on slewing unseen (a follow that took the pause for its arrival
        // ended 7 deg short, at 0.658 rad).
        Failure{"front_right_tilt_forward_paused_seed43",
                {"hover_tilt_lock", "", "  - {actuator: tilt_front_right, kind: lock, angle_rad: 0.7853, at_time_s: 5.0}\n", 43, 12},
                0.035, 0.2, true},
        // In the hover after the whole mission's back-transition: the wing carried the weight
        // in the transitions, which the ground test took for a ground at the cruise altitude,
        // and the path slept to the landing (nothing named, the lost rotor crashed at 102 deg).
        Failure{"rear_left_lost_after_the_back_transition",
                {"mission_nominal", "", "  - {actuator: rotor_rear_left, kind: loss, efficiency: 0.0, at_time_s: 70.0}\n", 42},
                0.1, 0.06, true},
        Failure{"front_left_tilt_after_the_back_transition",
                {"mission_nominal", "", "  - {actuator: tilt_front_left, kind: lock, angle_rad: 0.4, at_time_s: 65.0}\n", 42},
                0.035, 0.3, true},
        Failure{"front_left_tilt_forward_seed1234",
                {"hover_tilt_lock", "", "  - {actuator: tilt_front_left, kind: lock, angle_rad: 0.6, at_time_s: 5.2}\n", 1234},
                0.035, 0.2, false}),
    [](const ::testing::TestParamInfo<Failure>& i) { return std::string(i.param.label); });

class NominalHoverWithoutFeedback : public ::testing::TestWithParam<Flight> {};

TEST_P(NominalHoverWithoutFeedback, IdentifiesNothing) {
  const ScenarioSetup setup = setup_of(GetParam());
  ASSERT_TRUE(setup.faults.empty());
  const Flown f = fly(setup);
  EXPECT_GT(f.hover_samples * setup.controller.dt_s, 0.8 * setup.definition.run_duration_s()) << "the rotor-borne path ran";
  EXPECT_EQ(f.faults.count, 0);
  // Without a report the flight is the unaware one: the gusty hover's own bounds are the
  // controller's, not the identifier's.
}

INSTANTIATE_TEST_SUITE_P(Nominal, NominalHoverWithoutFeedback,
                         ::testing::Values(Flight{"hover_nominal", "", "", 42}, Flight{"hover_nominal", "gusty_hover", "", 42},
                                           Flight{"hover_nominal", "gusty_hover", "", 7},
                                           Flight{"hover_nominal", "gusty_hover", "", 1234}),
                         [](const ::testing::TestParamInfo<Flight>& i) {
                           return i.param.scenario + (i.param.sim.empty() ? std::string() : "_" + i.param.sim) + "_seed" +
                                  std::to_string(i.param.sensor_seed);
                         });

// Landing: the gear touches while the rotors still carry most of the weight (the controller
// spools down only once it has seen the touchdown), and the ground's push is a wrench no
// actuator explains. The touchdown's impact marks the ground, and the rotor-borne path sleeps
// from then on (before, it ran on the ground for the 1.7-6.4 s to the spool-down and fitted the
// ground's push: rear-left rotor at 0.53 with confidence 1.0, dropped on its explained
// fraction only).
TEST(LandingWithoutFeedback, TheRotorBornePathSleepsFromTheTouchdown) {
  const ScenarioSetup setup = setup_of(Flight{"mission_nominal", "", "", 42});
  ClosedLoop loop(setup, {FaultKnowledge::kIdentified, false, true});
  double touchdown_s = -1.0;
  int awake_after_touchdown = 0;
  while (loop.step()) {
    const bool on_ground = loop.plant().vehicle_state().on_ground;
    if (touchdown_s < 0.0 && on_ground && loop.time_s() > 10.0) touchdown_s = loop.time_s();
    // The impact's own sample may fall a bounce later: within the first second.
    if (touchdown_s >= 0.0 && loop.time_s() > touchdown_s + 1.0 && loop.identifier()->diagnostics().hover_active) {
      ++awake_after_touchdown;
    }
  }
  ASSERT_GT(touchdown_s, 0.0) << "the mission landed";
  EXPECT_EQ(awake_after_touchdown, 0) << "the rotor-borne path ran on the ground";
  EXPECT_EQ(loop.identifier()->faults().count, 0);
  EXPECT_TRUE(loop.result().summary.passed);
}

}  // namespace
}  // namespace vtol::scenario
