// Plate coefficients and the sign conventions of the aerodynamic wrench.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_support.hpp"
#include "vtol/sim/aerodynamics.hpp"

namespace vtol::sim {
namespace {

using test::tiltrotor;

const vehicle::PlateDescription& wing() { return tiltrotor().plates.front(); }

TEST(PlateCoefficients, LinearLiftBelowStallWithTheZeroLiftOffset) {
  const auto& p = wing();
  const LiftDragCoefficients at_zero_lift = plate_coefficients(p, p.zero_lift_alpha_rad);
  EXPECT_NEAR(at_zero_lift.lift, 0.0, 1e-12);
  EXPECT_NEAR(at_zero_lift.drag, p.drag_zero, 1e-12);
  const double alpha = p.zero_lift_alpha_rad + 0.1;
  const LiftDragCoefficients c = plate_coefficients(p, alpha);
  EXPECT_NEAR(c.lift, p.lift_slope_per_rad * 0.1, 1e-12);
  EXPECT_NEAR(c.drag, p.drag_zero + p.induced_drag_factor * c.lift * c.lift, 1e-12);  // drag polar
}

TEST(PlateCoefficients, LiftFallsPastStallAndStaysContinuous) {
  const auto& p = wing();
  const double stall = p.zero_lift_alpha_rad + p.stall_alpha_rad;
  const double peak = plate_coefficients(p, stall).lift;
  EXPECT_LT(plate_coefficients(p, stall + 0.1).lift, peak);
  EXPECT_LT(plate_coefficients(p, stall - 0.1).lift, peak);
  // No jump at the stall angle or where the flat plate takes over.
  for (double a = -M_PI; a < M_PI; a += 1e-3) {
    const auto c0 = plate_coefficients(p, a), c1 = plate_coefficients(p, a + 1e-6);
    EXPECT_NEAR(c0.lift, c1.lift, 1e-4) << "alpha " << a;
    EXPECT_NEAR(c0.drag, c1.drag, 1e-4) << "alpha " << a;
    EXPECT_GE(c0.drag, 0.0);
  }
  // Broadside: a flat plate at 90 deg has no lift and drag coefficient 2.
  const auto broadside = plate_coefficients(p, p.zero_lift_alpha_rad + M_PI / 2);
  EXPECT_NEAR(broadside.lift, 0.0, 1e-9);
  EXPECT_NEAR(broadside.drag, 2.0, 1e-9);
}

TEST(AirData, AngleOfAttackAndSideslipFromBodyAirVelocity) {
  const AirData a = air_data(Eigen::Vector3d(10.0, 2.0, 1.0));
  EXPECT_NEAR(a.airspeed_mps, std::sqrt(105.0), 1e-12);
  EXPECT_NEAR(a.angle_of_attack_rad, std::atan2(1.0, 10.0), 1e-12);
  EXPECT_NEAR(a.sideslip_rad, std::asin(2.0 / std::sqrt(105.0)), 1e-12);
}

class AeroWrench : public ::testing::Test {
 protected:
  AerodynamicModel model{tiltrotor()};
  const Eigen::Vector3d cruise{18.0, 0.0, 0.0};
  const Eigen::Vector3d no_rotation = Eigen::Vector3d::Zero();
  BodyWrench with_surface(const std::string& name, double deflection_rad) const {
    SurfaceDeflections d = SurfaceDeflections::Zero();
    const int index = tiltrotor().actuator_index(name) - tiltrotor().surface_index(0);
    d[index] = deflection_rad;
    return model.wrench(cruise, no_rotation, d);
  }
  BodyWrench clean() const { return model.wrench(cruise, no_rotation, SurfaceDeflections::Zero()); }
};

TEST_F(AeroWrench, LevelFlowLiftsUpAndDragsBack) {
  const BodyWrench w = clean();
  EXPECT_LT(w.force_body_n.z(), 0.0);  // lift is up (-z body)
  EXPECT_LT(w.force_body_n.x(), 0.0);  // drag is back
  EXPECT_NEAR(w.force_body_n.y(), 0.0, 1e-9);
  EXPECT_NEAR(w.moment_body_nm.x(), 0.0, 1e-9);
  EXPECT_NEAR(w.moment_body_nm.z(), 0.0, 1e-9);
}

TEST_F(AeroWrench, SurfacesFollowTheAircraftSignConventions) {
  const BodyWrench base = clean();
  // Positive aileron (both) rolls right.
  const double roll = with_surface("aileron_left", 0.1).moment_body_nm.x() + with_surface("aileron_right", 0.1).moment_body_nm.x() -
                      2.0 * base.moment_body_nm.x();
  EXPECT_GT(roll, 0.0);
  // Positive elevator (trailing edge down) pitches nose down.
  EXPECT_LT(with_surface("elevator", 0.1).moment_body_nm.y() - base.moment_body_nm.y(), 0.0);
  // Positive rudder yaws left.
  EXPECT_LT(with_surface("rudder", 0.1).moment_body_nm.z() - base.moment_body_nm.z(), 0.0);
}

TEST_F(AeroWrench, RotationIsDampedOnEveryAxis) {
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d rate = Eigen::Vector3d::Zero();
    rate[axis] = 0.5;
    const BodyWrench w = model.wrench(cruise, rate, SurfaceDeflections::Zero());
    EXPECT_LT(w.moment_body_nm[axis] - clean().moment_body_nm[axis], 0.0) << "axis " << axis;
  }
}

TEST_F(AeroWrench, WeathervanesIntoSideslipAndIsStaticallyStableInPitch) {
  // Air from the right (sideslip > 0): the tail yaws the nose right, into the wind.
  const BodyWrench slip = model.wrench(Eigen::Vector3d(18.0, 2.0, 0.0), no_rotation, SurfaceDeflections::Zero());
  EXPECT_GT(slip.moment_body_nm.z(), 0.0);
  // More angle of attack pitches the nose down.
  const BodyWrench up = model.wrench(Eigen::Vector3d(18.0, 0.0, 1.0), no_rotation, SurfaceDeflections::Zero());
  EXPECT_LT(up.moment_body_nm.y(), clean().moment_body_nm.y());
}

TEST_F(AeroWrench, ScalesWithDynamicPressure) {
  const BodyWrench slow = model.wrench(cruise / 2.0, no_rotation, SurfaceDeflections::Zero());
  EXPECT_NEAR(slow.force_body_n.z() * 4.0, clean().force_body_n.z(), 1e-9);
}

TEST(RotorLoads, ThrustAlongTheArmAndDragTorqueAgainstTheSpin) {
  const auto& rotor = tiltrotor().rotors[0];  // counter-clockwise seen from above
  ASSERT_EQ(rotor.spin, vehicle::SpinDirection::kCounterClockwise);
  const RotorLoads hover = rotor_loads(rotor, 10.0, 700.0, 0.0, Eigen::Vector3d::Zero(), 0.0);
  EXPECT_TRUE(hover.force_body_n.isApprox(Eigen::Vector3d(0.0, 0.0, -10.0)));
  // A ccw rotor's reaction torque turns the body clockwise seen from above: +z body (yaw right).
  EXPECT_NEAR(hover.torque_body_nm.z(), rotor.drag_torque_coefficient_m * 10.0, 1e-12);
  const RotorLoads forward = rotor_loads(rotor, 10.0, 700.0, M_PI / 2, Eigen::Vector3d::Zero(), 0.0);
  EXPECT_TRUE(forward.force_body_n.isApprox(Eigen::Vector3d(10.0, 0.0, 0.0), 1e-12));
  // Edgewise flow makes an in-plane drag opposite to the flow.
  const RotorLoads edgewise = rotor_loads(rotor, 10.0, 700.0, 0.0, Eigen::Vector3d(5.0, 0.0, 0.0), 1e-4);
  EXPECT_NEAR(edgewise.force_body_n.x(), -1e-4 * 700.0 * 5.0, 1e-12);
}

}  // namespace
}  // namespace vtol::sim
