// The signature fit on synthetic residuals made from the effectiveness model itself: each
// single failure (a stuck surface while the command moves, a lost rotor) is named with its
// value, the two ailerons (parallel in roll) are not confused, and a change no actuator
// explains is not accepted.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "support.hpp"

namespace vtol::identification::test {
namespace {

constexpr std::uint32_t kSurfaces = 0xF00u;  // actuators 8..11
constexpr std::uint32_t kAll = 0xFFFu;

// Cruise at 18 m/s: rotors forward at 2.25 N, small surface trims.
ActuatorVector cruise_state() {
  ActuatorVector u = ActuatorVector::Zero();
  for (int r = 0; r < 4; ++r) {
    u[r] = 2.25;
    u[4 + r] = 1.5;
  }
  u[8] = 0.01;
  u[9] = -0.01;
  u[10] = -0.02;
  return u;
}

struct Synthetic {
  vehicle::EffectivenessModel model{tiltrotor()};
  double q_pa = model.dynamic_pressure_pa(18.0);
  Eigen::Matrix<double, 6, 1> weights;
  std::mt19937 rng{3};
  Synthetic() {
    const ResidualConfig& c = repository_config().residual;
    weights << c.force_scale_n.cwiseProduct(c.force_scale_n).cwiseInverse(), c.moment_scale_nm.cwiseProduct(c.moment_scale_nm).cwiseInverse();
  }
  // Residual noise at 0.5 x the configured scale per axis.
  Wrench noise() {
    std::normal_distribution<double> n(0.0, 0.5);
    const ResidualConfig& c = repository_config().residual;
    Wrench w;
    for (int i = 0; i < 3; ++i) w[i] = c.force_scale_n[i] * n(rng), w[3 + i] = c.moment_scale_nm[i] * n(rng);
    return w;
  }
};

// 25 samples (0.1 s) of a lock at `stuck_rad` on `actuator` while its command moves.
FitDecision fit_lock(Synthetic& s, int actuator, double stuck_rad, std::uint32_t mask) {
  SignatureFit fit(tiltrotor(), repository_config());
  fit.start(mask);
  for (int k = 0; k < 25; ++k) {
    ActuatorVector u = cruise_state();
    u[actuator] += 0.05 * std::sin(0.3 * k);  // the controller reacting
    const vehicle::EffectivenessMatrix b = s.model.matrix(u, s.q_pa);
    const Wrench r = b.col(actuator) * (stuck_rad - u[actuator]) + s.noise();
    fit.add(r, b, u, s.weights);
  }
  return fit.decide();
}

TEST(SignatureFit, EachStuckSurfaceIsNamedWithItsAngle) {
  Synthetic s;
  for (int surface = 8; surface < 12; ++surface) {
    SCOPED_TRACE(tiltrotor().actuators[static_cast<std::size_t>(surface)].name);
    const double stuck_rad = surface % 2 == 0 ? 0.26 : -0.2;
    const FitDecision d = fit_lock(s, surface, stuck_rad, kSurfaces);
    EXPECT_TRUE(d.accepted);
    EXPECT_EQ(d.actuator, surface);
    EXPECT_EQ(d.kind, FaultKind::kLock);
    EXPECT_NEAR(d.value, stuck_rad, 0.01);
    EXPECT_GT(d.explained_fraction, 0.9);
  }
}

TEST(SignatureFit, LeftAndRightAileronAreToldApart) {
  // Same roll moment, opposite heave force and pitch moment: the fit uses all six axes.
  Synthetic s;
  const FitDecision left = fit_lock(s, 8, 0.26, kSurfaces);
  const FitDecision right = fit_lock(s, 9, 0.26, kSurfaces);
  EXPECT_EQ(left.actuator, 8);
  EXPECT_EQ(left.runner_up, 9);
  EXPECT_EQ(right.actuator, 9);
  EXPECT_GE(left.confidence, repository_config().residual.min_confidence);
  EXPECT_GE(right.confidence, repository_config().residual.min_confidence);
}

TEST(SignatureFit, AHealthySurfaceHeldAtItsStopIsNotNamedStuckThere) {
  // The allocator holds the left aileron on its stop while the plant gives a little more
  // than the model says (a back-transition near the stall): the fit's angle lies beyond the
  // stop. Clamped to the stop, that hypothesis explains nothing: the surface is where it is
  // commanded. Judged at the unclamped angle it was named stuck at -0.53 in a gusty cruise.
  Synthetic s;
  const vehicle::ActuatorInfo& aileron = tiltrotor().actuators[8];
  SignatureFit fit(tiltrotor(), repository_config());
  fit.start(kSurfaces);
  for (int k = 0; k < 25; ++k) {
    ActuatorVector u = cruise_state();
    u[8] = aileron.min;
    const vehicle::EffectivenessMatrix b = s.model.matrix(u, s.q_pa);
    fit.add(b.col(8) * -0.04 + s.noise(), b, u, s.weights);
  }
  const FitDecision d = fit.decide();
  EXPECT_FALSE(d.accepted && d.actuator == 8) << "named at " << d.value << ", explaining " << d.explained_fraction;
  // The same change where the surface is commanded inside its travel is a lock 0.04 rad off.
  SignatureFit inside(tiltrotor(), repository_config());
  inside.start(kSurfaces);
  for (int k = 0; k < 25; ++k) {
    ActuatorVector u = cruise_state();
    u[8] = -0.3;
    const vehicle::EffectivenessMatrix b = s.model.matrix(u, s.q_pa);
    inside.add(b.col(8) * -0.04 + s.noise(), b, u, s.weights);
  }
  const FitDecision named = inside.decide();
  EXPECT_TRUE(named.accepted);
  EXPECT_EQ(named.actuator, 8);
  EXPECT_NEAR(named.value, -0.34, 0.01);
}

TEST(SignatureFit, LostRotorIsALossNearZeroEfficiency) {
  Synthetic s;
  SignatureFit fit(tiltrotor(), repository_config());
  fit.start(kAll);
  for (int k = 0; k < 25; ++k) {
    ActuatorVector u = cruise_state();
    u[1] = 2.25 + 0.5 * std::sin(0.2 * k);
    const vehicle::EffectivenessMatrix b = s.model.matrix(u, s.q_pa);
    fit.add(-b.col(1) * u[1] + s.noise(), b, u, s.weights);  // rotor 1 gives nothing
  }
  const FitDecision d = fit.decide();
  EXPECT_TRUE(d.accepted);
  EXPECT_EQ(d.actuator, 1);
  EXPECT_EQ(d.kind, FaultKind::kLoss);
  EXPECT_NEAR(d.value, 0.0, 0.05);
}

TEST(SignatureFit, AChangeNoActuatorExplainsIsNotAccepted) {
  // A pure yaw-and-side-force change of the wrong sign pairing for the rudder, plus a
  // forward force: no single column fits it.
  Synthetic s;
  SignatureFit fit(tiltrotor(), repository_config());
  fit.start(kSurfaces);
  for (int k = 0; k < 25; ++k) {
    const ActuatorVector u = cruise_state();
    Wrench r;
    r << 2.0, 1.5, 0.0, 0.0, 0.0, 0.8;
    fit.add(r + s.noise(), s.model.matrix(u, s.q_pa), u, s.weights);
  }
  EXPECT_FALSE(fit.decide().accepted);
}

// The residual's wind columns in level cruise at 18 m/s, flying north.
WindColumns cruise_wind_columns() {
  const vehicle::EffectivenessModel model(tiltrotor());
  const WrenchResidual residual(tiltrotor(), model, repository_config().residual, "test", kDtS);
  sensing::SensorSample sample;
  sample.velocity_ned_mps = Eigen::Vector3d(18.0, 0.0, 0.0);
  sample.airspeed_valid = true;
  sample.airspeed_mps = 18.0;
  return residual.wind_columns(sample, Eigen::Vector2d::Zero());
}

// 25 samples of an unseen gust of `gust_mps` along body y (column 0) or z (column 1), the
// actuators healthy and their commands moving as the controller answers it.
FitDecision fit_gust(Synthetic& s, int axis, double gust_mps, const ResidualConfig& config) {
  const WindColumns wind = cruise_wind_columns();
  SignatureFit fit(tiltrotor(), config);
  fit.start(kAll);
  for (int k = 0; k < 25; ++k) {
    ActuatorVector u = cruise_state();
    u[11] += 0.05 * std::sin(0.3 * k);
    u[10] += 0.03 * std::sin(0.2 * k);
    fit.add(wind.col(axis) * gust_mps + s.noise(), s.model.matrix(u, s.q_pa), u, s.weights, wind);
  }
  return fit.decide();
}

TEST(SignatureFit, ASideGustLoadsTheFinAsTheRudderDoes) {
  // Why the wind competes: a lateral gust's columns lie almost along the rudder's (both act
  // through the fin), so without the wind hypotheses the gust is taken for a stuck rudder.
  Synthetic s;
  const vehicle::EffectivenessMatrix b = s.model.matrix(cruise_state(), s.q_pa);
  const Wrench rudder = b.col(11).cwiseProduct(s.weights.cwiseSqrt());
  const Wrench side_gust = cruise_wind_columns().col(0).cwiseProduct(s.weights.cwiseSqrt());
  EXPECT_GT(std::abs(rudder.normalized().dot(side_gust.normalized())), 0.9);

  ResidualConfig without = repository_config().residual;
  without.wind_hypotheses = false;
  const FitDecision taken = fit_gust(s, 0, 2.0, without);
  EXPECT_TRUE(taken.accepted);
  EXPECT_EQ(taken.actuator, 11);
}

TEST(SignatureFit, AnUnseenGustNamesNothing) {
  Synthetic s;
  ASSERT_TRUE(repository_config().residual.wind_hypotheses);
  for (int axis = 0; axis < 2; ++axis) {
    for (double gust_mps : {-2.0, 1.0, 3.0}) {
      SCOPED_TRACE("axis " + std::to_string(axis) + ", gust " + std::to_string(gust_mps) + " m/s");
      const FitDecision d = fit_gust(s, axis, gust_mps, repository_config().residual);
      EXPECT_FALSE(d.accepted);
      EXPECT_TRUE(d.wind_explained);
    }
  }
}

TEST(SignatureFit, EveryStuckSurfaceIsStillNamedWhileTheWindCompetes) {
  // A lock's residual follows its command (b (c - u)), a gust does not: with the command
  // moving as the controller moves it, each surface lock still beats both wind hypotheses.
  Synthetic s;
  const WindColumns wind = cruise_wind_columns();
  for (int surface = 8; surface < 12; ++surface) {
    SCOPED_TRACE(tiltrotor().actuators[static_cast<std::size_t>(surface)].name);
    const double stuck_rad = surface % 2 == 0 ? 0.26 : -0.2;
    SignatureFit fit(tiltrotor(), repository_config());
    fit.start(kAll);
    for (int k = 0; k < 25; ++k) {
      ActuatorVector u = cruise_state();
      u[surface] += 0.05 * std::sin(0.3 * k);
      const vehicle::EffectivenessMatrix b = s.model.matrix(u, s.q_pa);
      fit.add(b.col(surface) * (stuck_rad - u[surface]) + s.noise(), b, u, s.weights, wind);
    }
    const FitDecision d = fit.decide();
    EXPECT_TRUE(d.accepted);
    EXPECT_FALSE(d.wind_explained);
    EXPECT_EQ(d.actuator, surface);
    EXPECT_NEAR(d.value, stuck_rad, 0.02);
  }
}

}  // namespace
}  // namespace vtol::identification::test

namespace vtol::identification::test {
namespace {

// Hover: each rotor's tilt stuck far from its command (45 deg forward, 9 deg back) among
// the eight rotor and tilt hypotheses, with the hover path's noise: named with its angle
// (the exact signature; the Jacobian's would be 0.3 rad off at 45 deg), and never taken for
// a partial loss of its rotor.
TEST(SignatureFit, StuckTiltInHoverIsNamedWithItsAngleExactly) {
  const ResidualConfig& c = repository_config().hover_residual;
  Eigen::Matrix<double, 6, 1> w;
  w << c.force_scale_n.cwiseProduct(c.force_scale_n).cwiseInverse(), c.moment_scale_nm.cwiseProduct(c.moment_scale_nm).cwiseInverse();
  const vehicle::EffectivenessModel model(tiltrotor());
  std::mt19937 rng{5};
  std::normal_distribution<double> n(0.0, 0.5);
  for (int rotor = 0; rotor < 4; ++rotor) {
    for (const double stuck_rad : {0.785, -0.157}) {
      SignatureFit fit(tiltrotor(), c, kDtS);
      fit.start(0xFFu);
      for (int k = 0; k < 5; ++k) {
        ActuatorVector u = hover_command();
        u[4 + rotor] = 0.02 * std::sin(0.5 * k);
        ActuatorVector actual = u;
        actual[4 + rotor] = stuck_rad;
        Wrench r = model.wrench(actual, 0.0) - model.wrench(u, 0.0);
        for (int i = 0; i < 3; ++i) r[i] += c.force_scale_n[i] * n(rng), r[3 + i] += c.moment_scale_nm[i] * n(rng);
        fit.add(r, model.matrix(u, 0.0), u, w);
      }
      const FitDecision d = fit.decide();
      EXPECT_TRUE(d.accepted) << rotor << " " << stuck_rad;
      EXPECT_EQ(d.actuator, 4 + rotor);
      EXPECT_EQ(d.kind, FaultKind::kLock);
      EXPECT_NEAR(d.value, stuck_rad, 0.02);
    }
  }
}

// A rotor found during its spin-down (thrust ratio falling as the vehicle file's spin-down
// says): the efficiency reported is where it ends, not the window's mean.
TEST(SignatureFit, SpinningDownRotorIsReportedWhereItEnds) {
  const ResidualConfig& c = repository_config().hover_residual;
  const vehicle::EffectivenessModel model(tiltrotor());
  const double d = std::exp(-kDtS / tiltrotor().rotors[0].time_constant_down_s);
  for (const double efficiency : {0.0, 0.5}) {
    SignatureFit fit(tiltrotor(), c, kDtS);
    fit.start(0xFFu);
    double speed = 1.0;  // relative to healthy
    for (int k = 0; k < 3; ++k) {
      speed = std::sqrt(efficiency) + (speed - std::sqrt(efficiency)) * d;
      const ActuatorVector u = hover_command();
      const Wrench r = -(1.0 - speed * speed) * u[0] * model.rotor_unit_wrench(0, 0.0);
      fit.add(r, model.matrix(u, 0.0), u, Eigen::Matrix<double, 6, 1>::Ones());
    }
    const FitDecision decision = fit.decide();
    EXPECT_EQ(decision.actuator, 0);
    EXPECT_GT(decision.value, efficiency + 0.2) << "the mean over the spin-down";
    EXPECT_NEAR(fit.latest_efficiency(0), efficiency, 0.02);
  }
}

}  // namespace
}  // namespace vtol::identification::test
