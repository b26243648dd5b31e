// The judge on hand-made flights: every metric against a value worked out by hand, and
// every verdict able to fail.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "scenario_test_support.hpp"
#include "vtol/scenario/scenario_judge.hpp"

namespace vtol::scenario::test {
namespace {

constexpr double kDt = 0.004;
constexpr double kDeg = M_PI / 180.0;
const double kNoFailure = std::nan("");

ScenarioCriteria loose_criteria() {
  ScenarioCriteria c;
  c.max_attitude_error_deg = 10.0;
  c.max_altitude_loss_m = 1.0;
  c.max_cross_track_m = 1.0;
  c.max_final_position_error_m = 0.5;
  return c;
}

// Feeds `judge` from t0 to t1 (exclusive) with what `at(t)` makes of each step.
template <typename Step>
void fly(ScenarioJudge& judge, double t0, double t1, Step at) {
  for (double t = t0; t < t1 - 1e-9; t += kDt) {
    plant::VehicleTruth truth;
    control::ControlSetpoint setpoint;
    plant::ActuatorValues command = hover_command();
    at(t, truth, setpoint, command);
    truth.time_s = t;
    judge.update(t, truth, setpoint, command);
  }
}

const CriterionVerdict& verdict(const ScenarioSummary& s, const std::string& name) {
  for (const CriterionVerdict& v : s.verdicts) {
    if (name == v.criterion) return v;
  }
  throw std::runtime_error("no verdict " + name);
}

TEST(Judge, LevelHoverOnTheWaypointHasNoErrorAndPasses) {
  const control::Mission mission = hover_mission({{0, 0, -10}});
  ScenarioJudge judge(loose_criteria(), mission, tiltrotor(), kNoFailure, 10.0, kDt);
  fly(judge, 0.0, 10.0, [](double, plant::VehicleTruth& truth, control::ControlSetpoint& sp, plant::ActuatorValues&) {
    truth = hover_truth({0, 0, -10});
    sp = hover_setpoint(10.0);
  });
  const ScenarioSummary s = judge.summary();
  EXPECT_TRUE(s.passed);
  EXPECT_FALSE(s.crashed);
  EXPECT_NEAR(s.max_attitude_error_deg, 0.0, 1e-6);
  EXPECT_NEAR(s.altitude_loss_m, 0.0, 1e-9);
  EXPECT_NEAR(s.max_cross_track_m, 0.0, 1e-9);
  EXPECT_NEAR(s.final_position_error_m, 0.0, 1e-9);
  EXPECT_TRUE(s.mission_complete);
  EXPECT_FALSE(s.recovery_time_s.has_value());  // nothing failed
  EXPECT_NEAR(s.duration_s, 10.0 - kDt, 1e-6);
}

TEST(Judge, AttitudeErrorIsTheRotationAngleBetweenCommandAndTruth) {
  EXPECT_NEAR(attitude_error_deg({0, 0, 0}, plant::attitude_from_euler_rpy({12 * kDeg, 0, 0})), 12.0, 1e-9);
  EXPECT_NEAR(attitude_error_deg({0, 0, 30 * kDeg}, plant::attitude_from_euler_rpy({0, 0, -10 * kDeg})), 40.0, 1e-9);
  // The same tilt about a different heading is no error; the short way round across +-180.
  EXPECT_NEAR(attitude_error_deg({0, 5 * kDeg, 90 * kDeg}, plant::attitude_from_euler_rpy({0, 5 * kDeg, 90 * kDeg})), 0.0, 1e-6);
  EXPECT_NEAR(attitude_error_deg({0, 0, 175 * kDeg}, plant::attitude_from_euler_rpy({0, 0, -175 * kDeg})), 10.0, 1e-9);

  // A 12 deg roll held for a second fails a 10 deg bound and says when.
  ScenarioJudge judge(loose_criteria(), hover_mission({{0, 0, -10}}), tiltrotor(), kNoFailure, 5.0, kDt);
  fly(judge, 0.0, 5.0, [](double t, plant::VehicleTruth& truth, control::ControlSetpoint& sp, plant::ActuatorValues&) {
    truth = hover_truth({0, 0, -10}, {t >= 2.0 && t < 3.0 ? 12 * kDeg : 0.0, 0, 0});
    sp = hover_setpoint(10.0);
  });
  const ScenarioSummary s = judge.summary();
  EXPECT_NEAR(s.max_attitude_error_deg, 12.0, 1e-6);
  EXPECT_NEAR(s.max_attitude_error_time_s, 2.0, kDt);
  EXPECT_FALSE(verdict(s, "max_attitude_error_deg").passed);
  EXPECT_FALSE(s.passed);
}

TEST(Judge, AltitudeLossCountsFromTheFailureBelowWhereTheVehicleWasAndWasTold) {
  // Failure at 5 s at 10 m; a 3 m sag before it does not count, a 2 m sag after it does,
  // and a descent while landing (the command follows the vehicle down) never does.
  ScenarioJudge judge(loose_criteria(), hover_mission({{0, 0, -10}}), tiltrotor(), 5.0, 12.0, kDt);
  fly(judge, 0.0, 12.0, [](double t, plant::VehicleTruth& truth, control::ControlSetpoint& sp, plant::ActuatorValues&) {
    double altitude = 10.0;
    if (t >= 2.0 && t < 3.0) altitude = 7.0;
    if (t >= 6.0 && t < 7.0) altitude = 8.0;
    if (t >= 9.0) altitude = 4.0;
    truth = hover_truth({0, 0, -altitude});
    sp = hover_setpoint(t >= 9.0 ? altitude : 10.0);
    if (t >= 9.0) sp.phase = control::FlightPhase::kLanding;
  });
  EXPECT_NEAR(judge.summary().altitude_loss_m, 2.0, 1e-9);
}

TEST(Judge, AltitudeLossIsMeasuredAgainstACommandedDescent) {
  // Told to descend from 10 m to 6 m, the vehicle lags above the command (no loss), then
  // undershoots to 5.5 m: 0.5 m below the command.
  ScenarioJudge judge(loose_criteria(), hover_mission({{0, 0, -10}, {0, 0, -6}}), tiltrotor(), kNoFailure, 10.0, kDt);
  fly(judge, 0.0, 10.0, [](double t, plant::VehicleTruth& truth, control::ControlSetpoint& sp, plant::ActuatorValues&) {
    const double commanded = t < 1.0 ? 10.0 : 6.0;
    const double altitude = t < 1.0 ? 10.0 : (t < 5.0 ? 10.0 - (t - 1.0) : (t < 6.0 ? 5.5 : 6.0));
    truth = hover_truth({0, 0, -altitude});
    sp = hover_setpoint(commanded);
  });
  EXPECT_NEAR(judge.summary().altitude_loss_m, 0.5, 1e-9);
}

TEST(Judge, CrossTrackAndFinalErrorAgainstThePlannedPath) {
  // Legs start -> (20, 0) -> (20, 10): 3 m east of the first leg at its middle, 2 m above
  // it (not cross-track: vertical), ending 0.6 m south of and 0.75 m above the last
  // waypoint, inside its 1 m acceptance radius.
  ScenarioJudge judge(loose_criteria(), hover_mission({{20, 0, -10}, {20, 10, -10}}), tiltrotor(), kNoFailure, 10.0, kDt);
  fly(judge, 0.0, 10.0, [](double t, plant::VehicleTruth& truth, control::ControlSetpoint& sp, plant::ActuatorValues&) {
    Eigen::Vector3d p(0, 0, -10);
    if (t >= 2.0) p = {10, 3, -12};
    if (t >= 4.0) p = {20, 0, -10};
    if (t >= 6.0) p = {19.4, 10, -9.25};
    truth = hover_truth(p);
    sp = hover_setpoint(10.0);
  });
  const ScenarioSummary s = judge.summary();
  EXPECT_NEAR(s.max_cross_track_m, 3.0, 1e-9);
  EXPECT_NEAR(s.final_position_error_m, std::sqrt(0.6 * 0.6 + 0.75 * 0.75), 1e-9);
  EXPECT_TRUE(s.mission_complete);
  EXPECT_FALSE(verdict(s, "max_cross_track_m").passed);
  EXPECT_FALSE(verdict(s, "max_final_position_error_m").passed);
}

TEST(Judge, RecoveryTimeIsWhenCommandsAndAttitudeSettleForGood) {
  // Failure at 5 s: rotor 0 is cut to 0 N and the others jump to a transient 20 N, then
  // settle at 16 N from 7.5 s; the attitude error is 8 deg until 6 s. Commands settle
  // 2.5 s after the onset (within half the 0.5 s smoothing), the attitude 1 s after it.
  ScenarioCriteria c = loose_criteria();
  c.max_recovery_time_s = 3.0;
  ScenarioJudge judge(c, hover_mission({{0, 0, -10}}), tiltrotor(), 5.0, 15.0, kDt);
  fly(judge, 0.0, 15.0, [](double t, plant::VehicleTruth& truth, control::ControlSetpoint& sp, plant::ActuatorValues& u) {
    truth = hover_truth({0, 0, -10}, {t >= 5.0 && t < 6.0 ? 8 * kDeg : 0.0, 0, 0});
    sp = hover_setpoint(10.0);
    if (t >= 5.0) {
      u.head<4>() = t < 7.5 ? Eigen::Vector4d(0, 20, 20, 20) : Eigen::Vector4d(0, 16, 16, 16);
    }
  });
  const ScenarioSummary s = judge.summary();
  ASSERT_TRUE(s.recovery_time_s.has_value());
  EXPECT_NEAR(*s.command_settle_time_s, 2.5, 0.5);
  EXPECT_GT(*s.command_settle_time_s, 2.0);
  EXPECT_NEAR(*s.attitude_settle_time_s, 1.0, kDt);
  EXPECT_DOUBLE_EQ(*s.recovery_time_s, *s.command_settle_time_s);
  EXPECT_TRUE(verdict(s, "max_recovery_time_s").passed);
}

TEST(Judge, ChatterAtTheControlRateIsNotACommandThatHasNotSettled) {
  // After a step at the failure, a rotor chatters +-3 N from step to step around its new
  // value (the weak axis of a three-rotor hover): settled at the step, as its trend is.
  ScenarioJudge judge(loose_criteria(), hover_mission({{0, 0, -10}}), tiltrotor(), 5.0, 15.0, kDt);
  int k = 0;
  fly(judge, 0.0, 15.0, [&](double t, plant::VehicleTruth& truth, control::ControlSetpoint& sp, plant::ActuatorValues& u) {
    truth = hover_truth({0, 0, -10});
    sp = hover_setpoint(10.0);
    if (t >= 5.0) u[1] = 3.0 + ((k++ % 2) ? 3.0 : -3.0);
  });
  const ScenarioSummary s = judge.summary();
  ASSERT_TRUE(s.recovery_time_s.has_value());
  EXPECT_LT(*s.recovery_time_s, 0.6);
}

TEST(Judge, ACommandStillDriftingAtTheEndHasNotRecovered) {
  // A tilt creeping 0.1 rad/s until the end of the run: no recovery time, and a recovery
  // bound fails; there is no post-recovery phase, so a bound on it fails too.
  ScenarioCriteria c = loose_criteria();
  c.max_recovery_time_s = 20.0;
  c.command_quality.groups[static_cast<int>(ActuatorGroup::kTilts)].max_post_recovery_tv_per_s = 1.0;
  ScenarioJudge judge(c, hover_mission({{0, 0, -10}}), tiltrotor(), 5.0, 15.0, kDt);
  fly(judge, 0.0, 15.0, [](double t, plant::VehicleTruth& truth, control::ControlSetpoint& sp, plant::ActuatorValues& u) {
    truth = hover_truth({0, 0, -10});
    sp = hover_setpoint(10.0);
    if (t >= 5.0) u[tiltrotor().tilt_index(2)] = 0.1 * (t - 5.0);
  });
  const ScenarioSummary s = judge.summary();
  EXPECT_FALSE(s.recovery_time_s.has_value());
  EXPECT_FALSE(verdict(s, "max_recovery_time_s").passed);
  EXPECT_TRUE(std::isnan(s.command_quality.post_recovery.groups[static_cast<int>(ActuatorGroup::kTilts)].tv_per_s));
  EXPECT_FALSE(verdict(s, "command_quality.tilts.max_post_recovery_tv_per_s").passed);
  EXPECT_FALSE(s.passed);
}

TEST(Judge, CommandsWithoutPhysicalEffectNeedNotSettle) {
  // After the failure a tilt swings +-0.5 rad every second: with its rotor stopped it moves
  // no air and the recovery is immediate; with its rotor at 10 N it is a real command that
  // never settles. Surfaces swinging in hover (still air) likewise do not count.
  for (const double thrust_n : {0.0, 10.0}) {
    ScenarioJudge judge(loose_criteria(), hover_mission({{0, 0, -10}}), tiltrotor(), 5.0, 15.0, kDt);
    fly(judge, 0.0, 15.0, [&](double t, plant::VehicleTruth& truth, control::ControlSetpoint& sp, plant::ActuatorValues& u) {
      truth = hover_truth({0, 0, -10});
      sp = hover_setpoint(10.0);
      if (t < 5.0) return;
      const double swing = std::fmod(t, 2.0) < 1.0 ? 0.5 : -0.5;
      u[0] = thrust_n;
      u[tiltrotor().tilt_index(0)] = swing;
      u[tiltrotor().surface_index(2)] = swing;
    });
    const ScenarioSummary s = judge.summary();
    if (thrust_n == 0.0) {
      ASSERT_TRUE(s.recovery_time_s.has_value());
      EXPECT_LT(*s.recovery_time_s, 0.6);
    } else {
      EXPECT_FALSE(s.recovery_time_s.has_value());
    }
  }
}

TEST(Judge, ACrashFailsTheScenarioWhateverElse) {
  ScenarioCriteria c = loose_criteria();
  c.max_altitude_loss_m = 100.0;
  c.max_final_position_error_m = 100.0;
  ScenarioJudge judge(c, hover_mission({{0, 0, -10}}), tiltrotor(), 5.0, 10.0, kDt);
  fly(judge, 0.0, 10.0, [](double t, plant::VehicleTruth& truth, control::ControlSetpoint& sp, plant::ActuatorValues&) {
    truth = hover_truth({0, 0, t < 8.0 ? -10.0 : -0.2});
    truth.crashed = t >= 8.0;
    truth.on_ground = t >= 8.0;
    sp = hover_setpoint(10.0);
  });
  const ScenarioSummary s = judge.summary();
  EXPECT_TRUE(s.crashed);
  EXPECT_NEAR(s.crash_time_s, 8.0, kDt);
  EXPECT_FALSE(verdict(s, "no_crash").passed);
  EXPECT_FALSE(s.mission_complete);
  EXPECT_FALSE(s.recovery_time_s.has_value());
  EXPECT_FALSE(s.passed);
}

// Failure at 5 s: rotor 0 is lost (commanded 0 N, its stop), the others carry the weight;
// surface 0 chatters +-1 mrad the whole run, and after the failure surface 1 beats between
// neutral and -0.1 rad at the control rate.
ScenarioSummary quality_flight(const ScenarioCriteria& c, std::uint32_t failed_actuators) {
  const vehicle::VehicleDescription& v = tiltrotor();
  ScenarioJudge judge(c, hover_mission({{0, 0, -10}}), v, 5.0, 15.0, kDt, failed_actuators);
  int k = 0;
  fly(judge, 0.0, 15.0, [&](double t, plant::VehicleTruth& truth, control::ControlSetpoint& sp, plant::ActuatorValues& u) {
    truth = hover_truth({0, 0, -10});
    sp = hover_setpoint(10.0);
    const bool odd = k++ % 2;
    u[v.surface_index(0)] = odd ? 1e-3 : -1e-3;
    if (t < 5.0) return;
    u[v.thrust_index(0)] = 0.0;
    for (int r = 1; r < 4; ++r) u[v.thrust_index(r)] = v.weight_n() / 3.0;
    u[v.surface_index(1)] = odd ? -0.1 : 0.0;
  });
  return judge.summary();
}

TEST(Judge, CommandQualityBeforeTheFailureAndAfterTheRecovery) {
  const vehicle::VehicleDescription& v = tiltrotor();
  ScenarioCriteria c = loose_criteria();
  const auto rotors = static_cast<int>(ActuatorGroup::kRotors), surfaces = static_cast<int>(ActuatorGroup::kSurfaces);
  c.command_quality.groups[surfaces].max_tv_ratio = 3.0;
  c.command_quality.groups[rotors].max_on_limit_fraction = 0.05;
  const ScenarioSummary s = quality_flight(c, 1u << v.thrust_index(0));
  const CommandQualitySummary& q = s.command_quality;
  ASSERT_TRUE(s.recovery_time_s.has_value());  // the surfaces move no air: the rotors' step settles
  EXPECT_NEAR(q.pre_failure.start_s, 1.0, kDt);
  EXPECT_NEAR(q.pre_failure.end_s, 5.0, kDt);
  EXPECT_NEAR(q.post_recovery.start_s, 5.0 + *s.recovery_time_s, kDt);
  EXPECT_NEAR(q.post_recovery.end_s, 15.0 - kDt, 1e-6);  // the last step
  // 2 mrad per step before; after, 2 mrad + 0.1 rad per step.
  EXPECT_NEAR(q.pre_failure.groups[surfaces].tv_per_s, 2e-3 / kDt, 1e-6);
  EXPECT_NEAR(q.post_recovery.groups[surfaces].tv_per_s, 0.102 / kDt, 1e-6);
  EXPECT_NEAR(q.tv_ratio(ActuatorGroup::kSurfaces), 51.0, 1e-6);
  EXPECT_NEAR(q.judged().groups[surfaces].spread, 0.05, 1e-4);
  EXPECT_EQ(q.post_recovery.groups[rotors].tv_per_s, 0.0);
  EXPECT_EQ(q.post_recovery.groups[rotors].on_limit_fraction, 0.0);  // the lost rotor is not judged
  EXPECT_FALSE(verdict(s, "command_quality.surfaces.max_tv_ratio").passed);
  EXPECT_TRUE(verdict(s, "command_quality.rotors.max_on_limit_fraction").passed);
  EXPECT_FALSE(s.passed);

  // Not told which actuator failed, the judge sees a rotor on its stop; a loose ratio passes.
  c.command_quality.groups[surfaces].max_tv_ratio = 60.0;
  const ScenarioSummary unmasked = quality_flight(c, 0u);
  EXPECT_EQ(unmasked.command_quality.post_recovery.groups[rotors].on_limit_fraction, 1.0);
  EXPECT_FALSE(verdict(unmasked, "command_quality.rotors.max_on_limit_fraction").passed);
  EXPECT_TRUE(verdict(unmasked, "command_quality.surfaces.max_tv_ratio").passed);
}

TEST(Judge, SummaryJsonCarriesTheRequiredKeys) {
  ScenarioJudge judge(loose_criteria(), hover_mission({{0, 0, -10}}), tiltrotor(), kNoFailure, 2.0, kDt);
  fly(judge, 0.0, 2.0, [](double t, plant::VehicleTruth& truth, control::ControlSetpoint& sp, plant::ActuatorValues&) {
    truth = hover_truth({0, 0, t < 1.0 ? -10.0 : -9.7});
    sp = hover_setpoint(10.0);
  });
  const YAML::Node json = YAML::Load(to_json(judge.summary(), "hover_nominal", "nominal"));  // JSON is YAML
  for (const char* key : {"passed", "crashed", "max_attitude_error_deg", "altitude_loss_m", "max_cross_track_m",
                          "final_position_error_m", "recovery_time_s", "mission_complete", "criteria"}) {
    EXPECT_TRUE(json[key].IsDefined()) << key;
  }
  EXPECT_EQ(json["scenario"].as<std::string>(), "hover_nominal");
  EXPECT_TRUE(json["passed"].as<bool>());
  EXPECT_NEAR(json["altitude_loss_m"].as<double>(), 0.3, 1e-6);
  EXPECT_TRUE(json["recovery_time_s"].IsNull());
  EXPECT_EQ(json["criteria"].size(), 6u);  // no crash, four bounds, mission complete
  EXPECT_EQ(json["criteria"][2]["criterion"].as<std::string>(), "max_altitude_loss_m");
  EXPECT_TRUE(json["criteria"][2]["passed"].as<bool>());
  // Without a failure the whole run after the start-up is the judged phase.
  const YAML::Node quality = json["command_quality"];
  EXPECT_EQ(quality["judged_phase"].as<std::string>(), "pre_failure");
  EXPECT_NEAR(quality["pre_failure_window_s"][0].as<double>(), 1.0, kDt);
  EXPECT_TRUE(quality["post_recovery_window_s"][0].IsNull());
  for (const char* group : {"rotors", "tilts", "surfaces"}) {
    for (const char* key : {"pre_failure_tv_per_s", "post_recovery_tv_per_s", "spread", "on_limit_fraction"}) {
      EXPECT_TRUE(quality[group][key].IsDefined()) << group << "." << key;
    }
    EXPECT_EQ(quality[group]["pre_failure_tv_per_s"].as<double>(), 0.0) << group;  // the commands hold
    EXPECT_TRUE(quality[group]["post_recovery_tv_per_s"].IsNull());
  }
}

}  // namespace
}  // namespace vtol::scenario::test
