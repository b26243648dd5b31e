// Actuator feedback against the command through the actuator's lag: the lag model follows
// the vehicle file's time constants, a rotor whose thrust estimate collapses is a LOSS at
// efficiency 0 within the persistence time, a stuck tilt servo is a LOCK at its measured
// angle, and healthy actuators with sensor-grade noise and fast commands never are.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support.hpp"

namespace vtol::identification::test {
namespace {

TEST(ActuatorLag, RotorReachesItsCommandWithTheSpinUpTimeConstant) {
  vehicle::ActuatorLagModel lag(tiltrotor(), kDtS);
  ActuatorVector u = ActuatorVector::Zero();
  u[0] = 1.0;
  lag.reset(u);
  u[0] = 16.0;  // thrust 16 N: speed from sqrt(1/k) to sqrt(16/k), 4x
  const double tau_s = tiltrotor().rotors[0].time_constant_up_s;
  const int steps = static_cast<int>(std::lround(tau_s / kDtS * 3));
  for (int k = 0; k < steps; ++k) lag.step(u);
  // After 3 time constants the speed has covered 1 - e^-3 of its step.
  const double k_t = tiltrotor().rotors[0].thrust_coefficient_n_per_radps2;
  const double w0 = std::sqrt(1.0 / k_t), w1 = std::sqrt(16.0 / k_t);
  const double w = std::sqrt(lag.expected()[0] / k_t);
  EXPECT_NEAR((w - w0) / (w1 - w0), 1.0 - std::exp(-3.0 * steps * kDtS / (3 * tau_s)), 0.02);
}

TEST(ActuatorLag, ServoSlewIsRateLimited) {
  vehicle::ActuatorLagModel lag(tiltrotor(), kDtS);
  lag.reset(ActuatorVector::Zero());
  ActuatorVector u = ActuatorVector::Zero();
  const int tilt = tiltrotor().tilt_index(0);
  u[tilt] = 1.5;
  for (int k = 0; k < 25; ++k) lag.step(u);  // 0.1 s at the 2 rad/s slew limit
  EXPECT_NEAR(lag.expected()[tilt], 0.1 * tiltrotor().rotors[0].tilt_rate_limit_radps, 1e-9);
}

struct FeedbackRun {
  FaultIdentifier identifier{tiltrotor(), repository_config(), kDtS};
  std::mt19937 rng{7};
  vehicle::ActuatorLagModel plant{tiltrotor(), kDtS};  // the "true" actuators
};

TEST(FeedbackMonitor, LostRotorIsALossAtZeroWithinThePersistenceTime) {
  FeedbackRun run;
  const ActuatorVector u = hover_command();
  run.identifier.reset(u);
  run.plant.reset(u);
  std::normal_distribution<double> noise(0.0, 0.02);  // ~1 % thrust noise (ESC speed)
  const double onset_s = 1.0;
  ActuatorVector actual_command = u;
  double reported_s = -1.0;
  for (int k = 1; k <= 500; ++k) {
    const double t = k * kDtS;
    if (t >= onset_s) actual_command[0] = 0.0;  // the motor stops whatever it is told
    ActuatorVector fb = run.plant.step(actual_command);
    for (int i = 0; i < 4; ++i) fb[i] *= 1.0 + noise(run.rng);
    const sensing::SensorSample s = hover_sample(t, fb);
    const IdentifiedFaultSet& f = run.identifier.update({&s, u, 0.0});
    if (f.count > 0 && reported_s < 0.0) reported_s = t;
  }
  const IdentifiedFaultSet& f = run.identifier.faults();
  ASSERT_EQ(f.count, 1);
  EXPECT_EQ(f.faults[0].actuator, 0);
  EXPECT_EQ(f.faults[0].kind, FaultKind::kLoss);
  EXPECT_DOUBLE_EQ(f.faults[0].value, 0.0);
  EXPECT_EQ(f.faults[0].evidence, kEvidenceFeedback);
  // Spin-down below 75 % thrust takes one step, then the persistence time.
  EXPECT_GE(reported_s, onset_s + repository_config().rotor_loss.persistence_s - kDtS - 1e-9);
  EXPECT_LT(reported_s, onset_s + 0.06);
}

TEST(FeedbackMonitor, StuckTiltIsALockAtItsMeasuredAngle) {
  FeedbackRun run;
  ActuatorVector u = hover_command();
  run.identifier.reset(u);
  run.plant.reset(u);
  const int tilt = tiltrotor().tilt_index(2);
  std::normal_distribution<double> noise(0.0, 0.005);
  ActuatorVector actual = u;
  for (int k = 1; k <= 750; ++k) {
    const double t = k * kDtS;
    // The command sweeps the tilt; the servo sticks at 0.3 rad at 1 s.
    u[tilt] = 0.3 * std::sin(2.0 * t) + 0.3;
    actual[tilt] = t < 1.0 ? u[tilt] : actual[tilt];
    ActuatorVector fb = run.plant.step(actual);
    for (int i = 4; i < 8; ++i) fb[i] += noise(run.rng);
    const sensing::SensorSample s = hover_sample(t, fb);
    run.identifier.update({&s, u, 0.0});
  }
  const IdentifiedFaultSet& f = run.identifier.faults();
  ASSERT_EQ(f.count, 1);
  EXPECT_EQ(f.faults[0].actuator, tilt);
  EXPECT_EQ(f.faults[0].kind, FaultKind::kLock);
  const double stuck_rad = 0.3 * std::sin(2.0) + 0.3;
  EXPECT_NEAR(f.faults[0].value, stuck_rad, 0.02);
  // Detected once the command has moved min_disagreement_rad away, plus the persistence.
  EXPECT_GT(f.faults[0].detected_time_s, 1.0);
  EXPECT_LT(f.faults[0].detected_time_s, 1.4);
}

TEST(FeedbackMonitor, HealthyActuatorsWithFastCommandsAreNeverReported) {
  FeedbackRun run;
  ActuatorVector u = hover_command();
  run.identifier.reset(u);
  run.plant.reset(u);
  std::normal_distribution<double> thrust_noise(0.0, 0.02), angle_noise(0.0, 0.005);
  for (int k = 1; k <= 5000; ++k) {
    const double t = k * kDtS;
    // Steps and sweeps: thrust 2..22 N, tilts over 1 rad at the slew limit and back.
    for (int r = 0; r < 4; ++r) {
      u[r] = 12.0 + 10.0 * std::sin(3.0 * t + r);
      u[4 + r] = (static_cast<int>(t) + r) % 2 == 0 ? 1.2 : 0.0;
    }
    ActuatorVector fb = run.plant.step(u);
    for (int r = 0; r < 4; ++r) {
      fb[r] *= 1.0 + thrust_noise(run.rng);
      fb[4 + r] += angle_noise(run.rng);
    }
    const sensing::SensorSample s = hover_sample(t, fb);
    run.identifier.update({&s, u, 0.0});
  }
  EXPECT_EQ(run.identifier.faults().count, 0);
}

TEST(FeedbackMonitor, AHealthyRotorSpinningUpLateFromStandstillIsNoLoss) {
  // After a tilt lock the allocator parked a rotor at 0 N, then asked it for 45 N within a
  // few steps; in realtime the plant applied each command two periods after the step the
  // identifier paired it with. Spinning up, the rotor stayed below 0.75 of the expectation
  // for the whole persistence and was named lost. It is judged once its expected thrust
  // has settled near the command; then it agrees.
  FeedbackRun run;
  ActuatorVector u = hover_command();
  u[2] = 0.0;
  run.identifier.reset(u);
  run.plant.reset(u);
  ActuatorVector older = u, old = u;
  for (int k = 1; k <= 250; ++k) {
    if (k >= 50) u[2] = tiltrotor().rotors[2].max_thrust_n;
    const ActuatorVector fb = run.plant.step(older);
    older = old;
    old = u;
    const sensing::SensorSample s = hover_sample(k * kDtS, fb);
    run.identifier.update({&s, u, 0.0});
  }
  EXPECT_EQ(run.identifier.faults().count, 0);
  // Lost instead, the same rotor is named once the spin-up has settled.
  FeedbackRun lost;
  u = hover_command();
  u[2] = 0.0;
  lost.identifier.reset(u);
  lost.plant.reset(u);
  for (int k = 1; k <= 250; ++k) {
    if (k >= 50) u[2] = tiltrotor().rotors[2].max_thrust_n;
    ActuatorVector fb = lost.plant.step(u);
    fb[2] = 0.0;  // it never turns
    const sensing::SensorSample s = hover_sample(k * kDtS, fb);
    lost.identifier.update({&s, u, 0.0});
  }
  ASSERT_EQ(lost.identifier.faults().count, 1);
  EXPECT_EQ(lost.identifier.faults().faults[0].actuator, 2);
  EXPECT_EQ(lost.identifier.faults().faults[0].value, 0.0);
  EXPECT_LT(lost.identifier.faults().faults[0].detected_time_s, 50 * kDtS + 0.08);
}

TEST(FaultIdentifier, NonFiniteSamplesAreRejectedAndCounted) {
  FaultIdentifier identifier(tiltrotor(), repository_config(), kDtS);
  const ActuatorVector u = hover_command();
  identifier.reset(u);
  sensing::SensorSample s = hover_sample(0.004, u);
  s.gyro_body_radps.x() = std::nan("");
  identifier.update({&s, u, 0.0});
  ActuatorVector bad = u;
  bad[3] = INFINITY;
  const sensing::SensorSample ok = hover_sample(0.008, u);
  identifier.update({&ok, bad, 0.0});
  identifier.update({nullptr, u, 0.0});
  EXPECT_EQ(identifier.diagnostics().rejected_samples, 3u);
  EXPECT_EQ(identifier.faults().count, 0);
}

}  // namespace
}  // namespace vtol::identification::test
