// Effectiveness model: Jacobian against finite differences of the exact wrench, hover trim,
// and the sign conventions the vehicle file states (rotor reaction, surfaces).
#include <gtest/gtest.h>

#include <random>

#include "vtol/vehicle/effectiveness.hpp"

namespace vtol::vehicle {
namespace {

class EffectivenessTest : public ::testing::Test {
 protected:
  EffectivenessTest() : vehicle_(load_vehicle(kDefaultVehicleFile)), model_(vehicle_) {}

  // A random command within the actuator limits of the description.
  ActuatorVector random_command(std::mt19937& rng) const {
    ActuatorVector u;
    for (int i = 0; i < kActuatorCount; ++i) {
      std::uniform_real_distribution<double> d(vehicle_.actuators[i].min, vehicle_.actuators[i].max);
      u[i] = d(rng);
    }
    return u;
  }

  VehicleDescription vehicle_;
  EffectivenessModel model_;
};

TEST_F(EffectivenessTest, JacobianMatchesCentralDifferencesOfExactWrench) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> q_dist(0.0, 300.0), e_dist(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const ActuatorVector u = random_command(rng);
    const double q = q_dist(rng);
    ActuatorEfficiency e;
    for (int i = 0; i < kRotorCount; ++i) e.rotor[i] = e_dist(rng);
    for (int j = 0; j < kSurfaceCount; ++j) e.surface[j] = e_dist(rng);
    const EffectivenessMatrix b = model_.matrix(u, q, e);
    for (int k = 0; k < kActuatorCount; ++k) {
      const double h = 1e-6 * std::max(1.0, std::abs(u[k]));
      ActuatorVector up = u, um = u;
      up[k] += h;
      um[k] -= h;
      const Wrench fd = (model_.wrench(up, q, e) - model_.wrench(um, q, e)) / (2.0 * h);
      const double scale = std::max(1.0, fd.norm());
      EXPECT_LT((b.col(k) - fd).norm(), 1e-6 * scale) << "actuator " << vehicle_.actuators[k].name << " trial " << trial;
    }
  }
}

TEST_F(EffectivenessTest, RotorWrenchIsLinearInThrustSoTheLinearisationReproducesIt) {
  // With surfaces linear and rotors linear in thrust, B(u0) u0 minus the tilt terms is w(u0).
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    ActuatorVector u = random_command(rng);
    const double q = 150.0;
    const EffectivenessMatrix b = model_.matrix(u, q);
    ActuatorVector no_tilt = u;
    no_tilt.segment<kRotorCount>(kRotorCount).setZero();
    EXPECT_LT((b * no_tilt - model_.wrench(u, q)).norm(), 1e-9 * std::max(1.0, model_.wrench(u, q).norm()));
  }
}

TEST_F(EffectivenessTest, HoverTrimWithEqualThrustsCarriesTheWeightWithoutMoments) {
  ActuatorVector u = ActuatorVector::Zero();
  for (int i = 0; i < kRotorCount; ++i) u[vehicle_.thrust_index(i)] = vehicle_.weight_n() / kRotorCount;
  const Wrench w = model_.wrench(u, 0.0);
  EXPECT_NEAR(w[2], -vehicle_.weight_n(), 1e-9 * vehicle_.weight_n());
  EXPECT_NEAR(w[0], 0.0, 1e-9);
  EXPECT_NEAR(w[1], 0.0, 1e-9);
  EXPECT_LT(w.tail<3>().norm(), 1e-9) << "moments " << w.tail<3>().transpose();
}

TEST_F(EffectivenessTest, TiltingARotorForwardTurnsItsThrustForward) {
  for (int i = 0; i < kRotorCount; ++i) {
    const Wrench up = model_.rotor_unit_wrench(i, 0.0);
    const Wrench forward = model_.rotor_unit_wrench(i, M_PI / 2);
    EXPECT_NEAR(up[2], -1.0, 1e-12);
    EXPECT_NEAR(forward[0], 1.0, 1e-12);
    EXPECT_NEAR(forward[2], 0.0, 1e-12);
  }
}

TEST_F(EffectivenessTest, ReactionTorqueOpposesTheSpinAndScalesWithThrust) {
  // Seen from above, a counter-clockwise rotor turns the body clockwise: positive yaw in FRD.
  for (int i = 0; i < kRotorCount; ++i) {
    const RotorDescription& r = vehicle_.rotors[i];
    ActuatorVector u = ActuatorVector::Zero();
    u[vehicle_.thrust_index(i)] = 10.0;
    const double yaw_nm = model_.wrench(u, 0.0)[5];
    EXPECT_NEAR(yaw_nm, r.spin_sign() * r.drag_torque_coefficient_m * 10.0, 1e-12) << r.name;
  }
}

TEST_F(EffectivenessTest, SurfacesFollowTheAircraftConventionAndVanishWithoutAirspeed) {
  const double q = model_.dynamic_pressure_pa(vehicle_.envelope.cruise_airspeed_mps);
  EXPECT_NEAR(q, 0.5 * vehicle_.air_density_kgpm3 * std::pow(vehicle_.envelope.cruise_airspeed_mps, 2), 1e-12);
  auto moment = [&](const std::string& name, double q_pa) {
    ActuatorVector u = ActuatorVector::Zero();
    u[vehicle_.actuator_index(name)] = 0.1;
    return Wrench(model_.wrench(u, q_pa));
  };
  EXPECT_GT(moment("aileron_left", q)[3], 0.0) << "positive aileron rolls right";
  EXPECT_GT(moment("aileron_right", q)[3], 0.0) << "positive aileron rolls right";
  EXPECT_LT(moment("elevator", q)[4], 0.0) << "positive elevator pitches nose down";
  EXPECT_LT(moment("rudder", q)[5], 0.0) << "positive rudder yaws left";
  for (const char* name : {"aileron_left", "aileron_right", "elevator", "rudder"}) {
    EXPECT_EQ(moment(name, 0.0).norm(), 0.0) << name;
  }
}

TEST_F(EffectivenessTest, EfficiencyScalesWhatAnActuatorProduces) {
  std::mt19937 rng(3);
  const ActuatorVector u = random_command(rng);
  ActuatorEfficiency half;
  half.rotor.setConstant(0.5);
  half.surface.setConstant(0.5);
  EXPECT_LT((model_.wrench(u, 100.0, half) - 0.5 * model_.wrench(u, 100.0)).norm(), 1e-12);
  EXPECT_LT((model_.matrix(u, 100.0, half) - 0.5 * model_.matrix(u, 100.0)).norm(), 1e-12);
}

TEST_F(EffectivenessTest, RejectsAVehicleWithAnotherActuatorLayout) {
  VehicleDescription three_rotors = vehicle_;
  three_rotors.rotors.pop_back();
  EXPECT_THROW(EffectivenessModel bad(three_rotors), ConfigError);
  VehicleDescription no_rudder = vehicle_;
  no_rudder.surfaces.pop_back();
  EXPECT_THROW(EffectivenessModel bad(no_rudder), ConfigError);
}

}  // namespace
}  // namespace vtol::vehicle
