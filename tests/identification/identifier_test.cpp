// The whole identifier on a synthetic wing-borne flight: a rigid body whose specific force
// and angular acceleration are exactly the effectiveness model's actuator wrench plus the
// airframe estimate (so the residual is sensor noise only), with IMU noise of the sensor
// suite. A surface that sticks is named by the residual path within its trigger and fit
// windows; commands that move without a failure are never reported; at hover airspeed the
// residual path sleeps whatever the residual.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "support.hpp"

namespace vtol::identification::test {
namespace {

class SyntheticCruise {
 public:
  SyntheticCruise() : aero_(tiltrotor(), {repository_config().residual.aero_fade_start_mps, repository_config().residual.aero_fade_full_mps}) {
    for (int r = 0; r < 4; ++r) {
      trim_[r] = 2.25;
      trim_[4 + r] = 1.5;
    }
  }
  const ActuatorVector& trim() const { return trim_; }

  // Advances one step with the actuators physically at `actual` in an unseen wind (body
  // frame; the GNSS velocity does not show it, the airspeed shows its magnitude); returns
  // the sample.
  const sensing::SensorSample& step(const ActuatorVector& actual, double airspeed_mps,
                                    const Eigen::Vector3d& wind_body_mps = Eigen::Vector3d::Zero()) {
    const double q_pa = model_.dynamic_pressure_pa(airspeed_mps);
    const Eigen::Vector3d v_body(airspeed_mps, 0.0, 0.0);
    const Eigen::Vector3d air_body = v_body - wind_body_mps;
    const control::AeroWrench a = aero_.estimate(air_body, air_body.norm(), omega_);
    const Wrench w = model_.wrench(actual, q_pa);
    const Eigen::Matrix3d& J = tiltrotor().inertia_kgm2;
    const Eigen::Vector3d moment = w.tail<3>() + a.moment_body_nm - omega_.cross(J * omega_);
    const Eigen::Vector3d force = w.head<3>() + a.force_body_n;
    omega_ += kDtS * J.inverse() * moment;
    time_s_ += kDtS;
    std::normal_distribution<double> accel(0.0, 0.05), gyro(0.0, 0.003);
    sample_ = sensing::SensorSample();
    sample_.time_s = time_s_;
    sample_.accel_body_mps2 = force / tiltrotor().mass_kg + Eigen::Vector3d(accel(rng_), accel(rng_), accel(rng_));
    sample_.gyro_body_radps = omega_ + Eigen::Vector3d(gyro(rng_), gyro(rng_), gyro(rng_));
    sample_.airspeed_valid = true;
    sample_.airspeed_mps = air_body.norm();
    sample_.gnss_valid = true;
    sample_.velocity_ned_mps = v_body;
    sample_.actuator_count = tiltrotor().actuator_count();
    for (int i = 0; i < 8; ++i) {
      sample_.actuator_feedback_valid[static_cast<std::size_t>(i)] = true;
      sample_.actuator_feedback[i] = actual[i];
    }
    return sample_;
  }
  double dynamic_pressure_pa(double airspeed_mps) const { return model_.dynamic_pressure_pa(airspeed_mps); }
  // A slow rate damper, so the synthetic vehicle does not spin up: the command moves.
  ActuatorVector command(double time_s) const {
    ActuatorVector u = trim_;
    u[8] = 0.02 * std::sin(1.3 * time_s) - 0.05 * omega_.x();
    u[9] = -u[8];
    u[10] = 0.03 * std::sin(0.7 * time_s) + 0.05 * omega_.y();
    u[11] = 0.02 * std::sin(0.9 * time_s) - 0.05 * omega_.z();
    return u;
  }

 private:
  vehicle::EffectivenessModel model_{tiltrotor()};
  control::AirframeAeroEstimate aero_;
  ActuatorVector trim_ = ActuatorVector::Zero();
  Eigen::Vector3d omega_ = Eigen::Vector3d::Zero();
  double time_s_ = 0.0;
  std::mt19937 rng_{11};
  sensing::SensorSample sample_;
};

struct Outcome {
  IdentifiedFaultSet faults;
  IdentifierDiagnostics diagnostics;
};

// A detector's alarm heard by the identifier at `heard_s`, its onset at `onset_s`.
struct HeardAlarm {
  double heard_s = -1.0;  // < 0: none
  double onset_s = 0.0;
};

// A 1-cosine gust across the track (body y), unseen by GNSS.
struct SideGust {
  double start_s = 0.0;
  double duration_s = 0.0;  // 0: none
  double amplitude_mps = 0.0;
  Eigen::Vector3d at(double time_s) const {
    if (duration_s <= 0.0 || time_s < start_s || time_s > start_s + duration_s) return Eigen::Vector3d::Zero();
    return Eigen::Vector3d(0.0, 0.5 * amplitude_mps * (1.0 - std::cos(2.0 * M_PI * (time_s - start_s) / duration_s)), 0.0);
  }
};

// An actuator physically held at `rad` from `onset_s` until `until_s`.
struct Stuck {
  int actuator = -1;
  double onset_s = 0.0;
  double rad = 0.0;
  double until_s = std::numeric_limits<double>::infinity();
};

// Flies `duration_s` with the actuators of `stuck` held as they say; the first one's command
// runs away from its onset at `runaway_radps` (an allocator driving it to make up for it).
Outcome fly_stuck(double duration_s, double airspeed_mps, const std::vector<Stuck>& stuck, HeardAlarm alarm = {},
                  const IdentificationConfig& config = repository_config(), SideGust gust = {}, double runaway_radps = 0.0) {
  SyntheticCruise plant;
  FaultIdentifier identifier(tiltrotor(), config, kDtS);
  identifier.reset(plant.trim());
  vehicle::ActuatorLagModel servos(tiltrotor(), kDtS);
  servos.reset(plant.trim());
  ActuatorVector command = plant.trim();
  const int steps = static_cast<int>(std::lround(duration_s / kDtS));
  for (int k = 1; k <= steps; ++k) {
    ActuatorVector actual = servos.step(command);
    for (const Stuck& h : stuck) {
      if (k * kDtS >= h.onset_s && k * kDtS < h.until_s) actual[h.actuator] = h.rad;
    }
    const sensing::SensorSample& s = plant.step(actual, airspeed_mps, gust.at(k * kDtS));
    if (alarm.heard_s >= 0.0 && std::abs(s.time_s - alarm.heard_s) < 0.5 * kDtS) identifier.on_alarm("roll_rate", true, alarm.onset_s);
    identifier.update({&s, command, plant.dynamic_pressure_pa(airspeed_mps)});
    command = plant.command(s.time_s);
    if (!stuck.empty() && runaway_radps != 0.0 && s.time_s >= stuck.front().onset_s) {
      const Stuck& h = stuck.front();
      const vehicle::ActuatorInfo& a = tiltrotor().actuators[static_cast<std::size_t>(h.actuator)];
      command[h.actuator] = std::clamp(h.rad + runaway_radps * (s.time_s - h.onset_s), a.min, a.max);
    }
  }
  return {identifier.faults(), identifier.diagnostics()};
}

// Flies `duration_s`; from `onset_s` on, actuator `stuck` (if any) stays at `stuck_rad`.
Outcome fly(double duration_s, double airspeed_mps, int stuck = -1, double onset_s = 0.0, double stuck_rad = 0.0,
            HeardAlarm alarm = {}, const IdentificationConfig& config = repository_config(), SideGust gust = {},
            double runaway_radps = 0.0) {
  std::vector<Stuck> held;
  if (stuck >= 0) held.push_back({stuck, onset_s, stuck_rad});
  return fly_stuck(duration_s, airspeed_mps, held, alarm, config, gust, runaway_radps);
}

TEST(FaultIdentifier, StuckAileronIsNamedByTheWrenchResidual) {
  const double onset_s = 4.0;
  const Outcome o = fly(6.0, 18.0, 8, onset_s, 0.26);
  ASSERT_EQ(o.faults.count, 1);
  const IdentifiedFault& f = o.faults.faults[0];
  EXPECT_EQ(f.actuator, 8);
  EXPECT_EQ(f.kind, FaultKind::kLock);
  EXPECT_EQ(f.evidence, kEvidenceWrenchResidual);
  EXPECT_NEAR(f.value, 0.26, 0.02);
  // Window + trigger persistence + fit window, about 0.2 s.
  const ResidualConfig& c = repository_config().residual;
  EXPECT_GT(f.detected_time_s, onset_s + c.fit_window_s);
  EXPECT_LT(f.detected_time_s, onset_s + c.window_s + c.trigger_persistence_s + c.fit_window_s + 0.05);
}

TEST(FaultIdentifier, StuckElevatorIsNamedAtItsAngleWhileItsCommandRunsAway) {
  // The allocator drives the stuck elevator's command away at 2.5 rad/s (cruise_elevator_lock
  // does): the residual is a mean over its window, so the fit must pair it with the state
  // over the same window. Paired with the latest command, the angle came out 0.05 rad low.
  const Outcome o = fly(6.0, 18.0, 10, 4.0, 0.105, {}, repository_config(), {}, -2.5);
  ASSERT_EQ(o.faults.count, 1);
  EXPECT_EQ(o.faults.faults[0].actuator, 10);
  EXPECT_NEAR(o.faults.faults[0].value, 0.105, 0.01);
}

TEST(FaultIdentifier, StuckElevatorIsNamedWithItsAngle) {
  const Outcome o = fly(6.0, 18.0, 10, 4.0, 0.105);
  ASSERT_EQ(o.faults.count, 1);
  EXPECT_EQ(o.faults.faults[0].actuator, 10);
  EXPECT_NEAR(o.faults.faults[0].value, 0.105, 0.02);
}

TEST(FaultIdentifier, MovingCommandsWithoutAFailureAreNeverReported) {
  const Outcome o = fly(30.0, 18.0);
  EXPECT_TRUE(o.diagnostics.residual_active);
  EXPECT_EQ(o.faults.count, 0);
  EXPECT_EQ(o.diagnostics.triggers, 0);
}

TEST(FaultIdentifier, ResidualPathSleepsBelowItsAirspeed) {
  // A stuck rudder at 8 m/s (below min_airspeed_mps): nothing is fitted or reported.
  const Outcome o = fly(6.0, 8.0, 11, 3.0, 0.4);
  EXPECT_EQ(o.faults.count, 0);
  EXPECT_FALSE(o.diagnostics.residual_active);
  EXPECT_EQ(o.diagnostics.triggers, 0);
}

// Fusion with the detectors. A lock whose residual change stays between start_fraction and
// 1 x the trigger threshold (the repository's threshold raised to 80 to put this 0.1 rad
// aileron lock there, as a real fault smaller than the residual's noise floor would be).
IdentificationConfig with_trigger_threshold(double threshold, bool alarms = true) {
  IdentificationConfig c = repository_config();
  c.residual.trigger_threshold = threshold;
  c.alarms.enabled = alarms;
  return c;
}

TEST(FaultIdentifier, AnAlarmStartsAFitOnAChangeBelowTheTrigger) {
  const IdentificationConfig c = with_trigger_threshold(80.0);
  const Outcome alone = fly(8.0, 18.0, 8, 4.0, 0.1, {}, c);
  EXPECT_EQ(alone.faults.count, 0) << "the trigger alone fires: the case tests nothing";
  const Outcome fused = fly(8.0, 18.0, 8, 4.0, 0.1, {4.3, 4.1}, c);
  ASSERT_EQ(fused.faults.count, 1);
  const IdentifiedFault& f = fused.faults.faults[0];
  EXPECT_EQ(f.actuator, 8);
  EXPECT_EQ(f.kind, FaultKind::kLock);
  EXPECT_NEAR(f.value, 0.1, 0.02);
  EXPECT_EQ(f.evidence, kEvidenceWrenchResidual | kEvidenceDetectorAlarm);
  EXPECT_EQ(fused.diagnostics.alarm_starts, 1);
  EXPECT_GE(f.detected_time_s, 4.3);
  // Switched off, the same alarm changes nothing.
  EXPECT_EQ(fly(8.0, 18.0, 8, 4.0, 0.1, {4.3, 4.1}, with_trigger_threshold(80.0, false)).faults.count, 0);
}

TEST(FaultIdentifier, AnAlarmSoonAfterAReportCorroboratesIt) {
  const Outcome alone = fly(6.0, 18.0, 8, 4.0, 0.26);
  ASSERT_EQ(alone.faults.count, 1);
  EXPECT_EQ(alone.faults.faults[0].evidence, kEvidenceWrenchResidual);
  // The detectors hold their alarm: it is heard after the residual named the aileron.
  const Outcome fused = fly(6.0, 18.0, 8, 4.0, 0.26, {4.6, 4.3});
  ASSERT_EQ(fused.faults.count, 1);
  EXPECT_GT(4.6, fused.faults.faults[0].detected_time_s);
  EXPECT_EQ(fused.faults.faults[0].evidence, kEvidenceWrenchResidual | kEvidenceDetectorAlarm);
  EXPECT_EQ(fused.faults.faults[0].actuator, alone.faults.faults[0].actuator);
  // Long after it, the alarm is about something else.
  const Outcome later = fly(8.0, 18.0, 8, 4.0, 0.26, {7.5, 7.4});
  ASSERT_EQ(later.faults.count, 1);
  EXPECT_EQ(later.faults.faults[0].evidence, kEvidenceWrenchResidual);
}

TEST(FaultIdentifier, AGustNamesNothingAndTheIdentifierListensOnAtOnce) {
  // A 3 m/s side gust over 1 s turns the flow through the fin as the rudder would: the fit
  // takes it for wind, and a stuck aileron 0.6 s after the gust is named at its onset
  // (with a baseline warm-up after the dropped fit the identifier was deaf until ~5 s).
  const SideGust gust{2.0, 1.0, 3.0};
  const Outcome calm = fly(6.0, 18.0, -1, 0.0, 0.0, {}, repository_config(), gust);
  EXPECT_EQ(calm.faults.count, 0);
  EXPECT_GE(calm.diagnostics.wind_explained_fits, 1);
  IdentificationConfig no_wind = repository_config();
  no_wind.residual.wind_hypotheses = false;
  EXPECT_EQ(fly(6.0, 18.0, -1, 0.0, 0.0, {}, no_wind, gust).faults.count, 1) << "without the wind hypotheses the gust is a fault";

  const Outcome o = fly(6.0, 18.0, 8, 3.6, 0.2, {}, repository_config(), gust);
  ASSERT_EQ(o.faults.count, 1);
  const IdentifiedFault& f = o.faults.faults[0];
  EXPECT_EQ(f.actuator, 8);
  EXPECT_EQ(f.kind, FaultKind::kLock);
  EXPECT_NEAR(f.value, 0.2, 0.02);
  EXPECT_LT(f.detected_time_s - 3.6, 0.3);
}

TEST(FaultIdentifier, AnAlarmAloneNamesNothing) {
  // A nominal flight, an alarm raised at 10 s (a gust, a manoeuvre): the residual did not
  // change, so no fit starts and nothing is reported.
  const Outcome o = fly(15.0, 18.0, -1, 0.0, 0.0, {10.0, 9.8});
  EXPECT_EQ(o.faults.count, 0);
  EXPECT_EQ(o.diagnostics.alarm_starts, 0);
}

// The further-fault block set to the block's own thresholds: a second actuator is named on
// the evidence a first one needs.
IdentificationConfig without_further_fault_bar() {
  IdentificationConfig c = repository_config();
  c.residual.further_fault = {c.residual.fit_window_s, c.residual.min_explained_fraction, c.residual.min_confidence};
  return c;
}

TEST(FaultIdentifier, ASecondFailureIsNamedOnTheLongerFit) {
  // The elevator sticks, then the left aileron: both are named, the second no sooner than
  // the further-fault fit window after its onset.
  const std::vector<Stuck> both = {{10, 3.0, 0.105}, {8, 6.5, 0.26}};
  const Outcome o = fly_stuck(9.0, 18.0, both);
  ASSERT_EQ(o.faults.count, 2);
  EXPECT_EQ(o.faults.faults[0].actuator, 10);
  EXPECT_EQ(o.faults.faults[1].actuator, 8);
  EXPECT_NEAR(o.faults.faults[1].value, 0.26, 0.02);
  const ResidualConfig& c = repository_config().residual;
  EXPECT_GE(o.faults.faults[1].detected_time_s, 6.5 + c.further_fault.fit_window_s);
  // The block's own fit names it sooner.
  const Outcome bare = fly_stuck(9.0, 18.0, both, {}, without_further_fault_bar());
  ASSERT_EQ(bare.faults.count, 2);
  EXPECT_LT(bare.faults.faults[1].detected_time_s, o.faults.faults[1].detected_time_s);
}

TEST(FaultIdentifier, AShortDisturbanceAfterAFailureNamesNoSecondActuator) {
  // After the elevator sticks, the left aileron is held for 0.15 s and then moves as
  // commanded again (a wrench the model misses for a moment): a fit over the first fit
  // window alone takes it for a stuck aileron; the further-fault fit sees it end.
  const std::vector<Stuck> blip = {{10, 3.0, 0.105}, {8, 6.5, 0.26, 6.65}};
  const Outcome bare = fly_stuck(8.0, 18.0, blip, {}, without_further_fault_bar());
  ASSERT_EQ(bare.faults.count, 2);  // the case bites
  EXPECT_EQ(bare.faults.faults[1].actuator, 8);
  const Outcome o = fly_stuck(8.0, 18.0, blip);
  ASSERT_EQ(o.faults.count, 1);
  EXPECT_EQ(o.faults.faults[0].actuator, 10);
  EXPECT_GE(o.diagnostics.further_fault_drops, 1);
}

}  // namespace
}  // namespace vtol::identification::test
