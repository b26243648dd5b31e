// The airframe aerodynamic estimate against hand-computed plate aerodynamics of the
// repository vehicle (wings 2 x 0.5 m^2, lift slope 4.75, alpha0 -0.06 rad).
#include <gtest/gtest.h>

#include <cmath>

#include "closed_loop.hpp"
#include "vtol/control/airframe_aero_estimate.hpp"

namespace vtol::control {
namespace {

AirframeAeroEstimate make_estimate() {
  return AirframeAeroEstimate(test::repository_vehicle(), test::repository_controller_config().aero_estimate);
}

double dynamic_pressure(double v) { return 0.5 * test::repository_vehicle().air_density_kgpm3 * v * v; }

TEST(AeroEstimate, LevelCruiseLiftMatchesThePlateSumAndDragOpposesTheMotion) {
  const AirframeAeroEstimate est = make_estimate();
  const AeroWrench w = est.estimate({18, 0, 0}, 18.0, Eigen::Vector3d::Zero());
  // Lift at zero incidence: q * sum(A a (0 - alpha0)); only the wings have alpha0 != 0.
  double expected_lift = 0.0;
  for (const auto& p : test::repository_vehicle().plates) {
    if (p.normal_body.z() < -0.99) expected_lift += dynamic_pressure(18) * p.area_m2 * p.lift_slope_per_rad * -p.zero_lift_alpha_rad;
  }
  EXPECT_NEAR(-w.force_body_n.z(), expected_lift, 1e-6 * expected_lift);
  EXPECT_NEAR(expected_lift, 56.6, 0.5);  // 198 Pa x 1 m^2 x 0.285
  EXPECT_LT(w.force_body_n.x(), 0.0);     // drag
  EXPECT_NEAR(w.force_body_n.y(), 0.0, 1e-9);
  EXPECT_NEAR(w.moment_body_nm.x(), 0.0, 1e-9);  // symmetric wings
  EXPECT_NEAR(w.moment_body_nm.z(), 0.0, 1e-9);
  // Wing centre of pressure behind the CG: lift pitches the nose down.
  EXPECT_LT(w.moment_body_nm.y(), 0.0);
  EXPECT_NEAR(w.dynamic_pressure_pa, dynamic_pressure(18), 1e-9);
}

TEST(AeroEstimate, TrimAngleOfAttackMakesTheRequiredLift) {
  const AirframeAeroEstimate est = make_estimate();
  const double weight = test::repository_vehicle().weight_n();
  for (double v : {12.0, 14.0, 18.0, 22.0}) {
    const double alpha = est.trim_alpha_rad(weight, v);
    const AeroWrench w = est.estimate({v * std::cos(alpha), 0, v * std::sin(alpha)}, v, Eigen::Vector3d::Zero());
    // Lift is perpendicular to the flow: project the force on the lift direction.
    const Eigen::Vector3d lift_dir(std::sin(alpha), 0.0, -std::cos(alpha));
    EXPECT_NEAR(w.force_body_n.dot(lift_dir), weight, 0.01 * weight) << v << " m/s";
  }
  EXPECT_NEAR(est.trim_alpha_rad(weight, 18.0), -0.008, 0.003);  // the vehicle reference: CL ~ 0.25 at 18 m/s
}

TEST(AeroEstimate, FadesOutAtLowAirspeedAndScalesWithDynamicPressure) {
  const AirframeAeroEstimate est = make_estimate();
  const auto& cfg = test::repository_controller_config().aero_estimate;
  EXPECT_EQ(est.estimate({1.0, 0, 0}, cfg.min_airspeed_mps * 0.9, Eigen::Vector3d::Zero()).force_body_n.norm(), 0.0);
  // Hovering with a vertical flow: nothing.
  EXPECT_EQ(est.estimate({0, 0, 0.5}, 0.5, Eigen::Vector3d::Zero()).force_body_n.norm(), 0.0);
  const double f12 = est.estimate({12, 0, 0}, 12.0, Eigen::Vector3d::Zero()).force_body_n.norm();
  const double f24 = est.estimate({24, 0, 0}, 24.0, Eigen::Vector3d::Zero()).force_body_n.norm();
  EXPECT_NEAR(f24 / f12, 4.0, 1e-9);
}

TEST(AeroEstimate, SideslipMakesATailForceThatTurnsTheNoseIntoTheFlow) {
  const AirframeAeroEstimate est = make_estimate();
  // Moving forward and to the right (positive sideslip): the vertical tail pushes left and
  // yaws the nose right, into the relative wind.
  const AeroWrench w = est.estimate({18, 2, 0}, std::hypot(18.0, 2.0), Eigen::Vector3d::Zero());
  EXPECT_LT(w.force_body_n.y(), 0.0);
  EXPECT_GT(w.moment_body_nm.z(), 0.0);
}

TEST(AeroEstimate, RotationIsDamped) {
  const AirframeAeroEstimate est = make_estimate();
  const AeroWrench still = est.estimate({18, 0, 0}, 18.0, Eigen::Vector3d::Zero());
  const AeroWrench rolling = est.estimate({18, 0, 0}, 18.0, {1.0, 0.0, 0.0});
  EXPECT_NEAR(rolling.moment_body_nm.x() - still.moment_body_nm.x(),
              -test::repository_vehicle().damping_nm_per_radps_per_pa.x() * dynamic_pressure(18), 1e-9);
}

TEST(AeroEstimate, LiftCoefficientFallsPastStallAndNeverReverses) {
  const auto& wing = test::repository_vehicle().plates.front();
  const double at_stall = AirframeAeroEstimate::lift_coefficient(wing, wing.stall_alpha_rad);
  EXPECT_NEAR(at_stall, wing.lift_slope_per_rad * (wing.stall_alpha_rad - wing.zero_lift_alpha_rad), 1e-12);
  EXPECT_LT(AirframeAeroEstimate::lift_coefficient(wing, wing.stall_alpha_rad + 0.2), at_stall);
  EXPECT_EQ(AirframeAeroEstimate::lift_coefficient(wing, 1.4), 0.0);
  EXPECT_LT(AirframeAeroEstimate::lift_coefficient(wing, -wing.stall_alpha_rad), 0.0);
  EXPECT_EQ(AirframeAeroEstimate::lift_coefficient(wing, -1.4), 0.0);
}

}  // namespace
}  // namespace vtol::control
