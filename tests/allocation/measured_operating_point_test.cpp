// The operating point and startup command an allocator builds from measurements: one rule
// for the allocator node and the in-process loop.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_support.hpp"
#include "vtol/allocation/measured_operating_point.hpp"
#include "vtol/allocation/step_allocator.hpp"
#include "vtol/vehicle/actuator_lag.hpp"

namespace vtol::allocation {
namespace {

using testing::test_config;
using testing::test_vehicle;

TEST(StartupCommand, WithoutFeedbackIsTheTrimOfThePhaseNotZero) {
  // A cruise (air) start: the rotors are forward. Starting from zero would command every
  // tilt upright within the rate limit, and the vehicle pitched 25 deg in half a second.
  const auto& v = test_vehicle();
  const AllocationConfig c = test_config();
  const ActuatorVector u = startup_command(v, c, FlightPhase::kFixedWing, M_PI / 2, ActuatorFeedback());
  for (int r = 0; r < kRotorCount; ++r) {
    EXPECT_NEAR(u[v.tilt_index(r)], std::min(M_PI / 2, v.actuators[static_cast<std::size_t>(v.tilt_index(r))].max), 1e-12);
    EXPECT_NEAR(u[v.thrust_index(r)], c.thrust_trim_weight_fraction[static_cast<int>(FlightPhase::kFixedWing)] * v.weight_n() / 4,
                1e-9);
  }
  for (int s = 0; s < kSurfaceCount; ++s) EXPECT_EQ(u[v.surface_index(s)], c.surface_trim_rad);
}

TEST(StartupCommand, TakesFeedbackWhereItIsValidAndFinite) {
  const auto& v = test_vehicle();
  ActuatorFeedback f;
  f.valid[static_cast<std::size_t>(v.thrust_index(0))] = true;
  f.value[v.thrust_index(0)] = 7.5;
  f.valid[static_cast<std::size_t>(v.tilt_index(1))] = true;
  f.value[v.tilt_index(1)] = std::numeric_limits<double>::quiet_NaN();  // a bad sample is no feedback
  const ActuatorVector u = startup_command(v, test_config(), FlightPhase::kMultirotor, 0.0, f);
  EXPECT_EQ(u[v.thrust_index(0)], 7.5);
  EXPECT_EQ(u[v.tilt_index(1)], 0.0);
  EXPECT_NEAR(u[v.thrust_index(1)], v.weight_n() / 4, 1e-9);
}

TEST(StartupCommand, ARestartContinuesFromTheLastCommandWhereNoFeedbackSaysOtherwise) {
  // A restart without feedback after a motor loss: the trim would share the thrust among all
  // four rotors again; the last command (the lost rotor at zero, its neighbours high) is
  // where the actuators were left. Feedback still wins; a command beyond a limit is clamped.
  const auto& v = test_vehicle();
  ActuatorVector last = ActuatorVector::Zero();
  last[v.thrust_index(0)] = 0.0;
  last[v.thrust_index(1)] = 24.0;
  last[v.tilt_index(2)] = 0.2;
  last[v.surface_index(0)] = 10.0;  // beyond the surface's stop
  last[v.surface_index(1)] = std::numeric_limits<double>::quiet_NaN();  // not a command: the trim
  ActuatorFeedback f;
  f.valid[static_cast<std::size_t>(v.thrust_index(1))] = true;
  f.value[v.thrust_index(1)] = 20.0;
  const ActuatorVector u = startup_command(v, test_config(), FlightPhase::kMultirotor, 0.0, f, &last);
  EXPECT_EQ(u[v.thrust_index(0)], 0.0);
  EXPECT_EQ(u[v.thrust_index(1)], 20.0);
  EXPECT_EQ(u[v.tilt_index(2)], 0.2);
  EXPECT_EQ(u[v.surface_index(0)], v.actuators[static_cast<std::size_t>(v.surface_index(0))].max);
  EXPECT_EQ(u[v.surface_index(1)], test_config().surface_trim_rad);
}

TEST(MeasuredOperatingPoint, GroundSpeedStandsInForAMissingAirspeed) {
  const auto& v = test_vehicle();
  const vehicle::EffectivenessModel model(v);
  const ActuatorVector previous = ActuatorVector::Constant(0.3);
  const ActuatorVector expected = ActuatorVector::Constant(0.2);
  MeasuredAir air;
  air.ground_speed_mps = 17.0;
  const OperatingPoint missing = measured_operating_point(v, model, ActuatorFeedback(), air, previous, expected);
  EXPECT_DOUBLE_EQ(missing.dynamic_pressure_pa, model.dynamic_pressure_pa(17.0));
  air.airspeed_valid = true;
  air.airspeed_mps = 18.0;
  const OperatingPoint measured = measured_operating_point(v, model, ActuatorFeedback(), air, previous, expected);
  EXPECT_DOUBLE_EQ(measured.dynamic_pressure_pa, model.dynamic_pressure_pa(18.0));
  EXPECT_EQ(measured.previous_command, previous);
  for (int r = 0; r < kRotorCount; ++r) {
    EXPECT_EQ(measured.rotor_thrust_n[r], 0.2);  // no feedback: where the commands took them
    EXPECT_EQ(measured.tilt_rad[r], 0.2);
  }
}

TEST(StepAllocator, WithoutFeedbackLinearisesWhereTheCommandsHaveTakenTheActuators) {
  // Two allocators fly the same changing demand in cruise: one has no feedback, the other is
  // fed back exactly what the actuator-lag model makes of its own commands. Linearising
  // about the lagged state, the first allocates as the second does, step for step. About
  // its previous command instead, it put the tilt columns' thrust where the rotors had not
  // spun up yet, and after a surface lock in cruise its commands rang (docs/IDENTIFICATION.md).
  const auto& v = test_vehicle();
  const AllocationConfig c = test_config();
  testing::ScriptedClock clock_a, clock_b;
  StepAllocator without(v, c, clock_a, SolverKind::kActiveSet);
  StepAllocator with(v, c, clock_b, SolverKind::kActiveSet);
  vehicle::ActuatorLagModel actuators(v, c.control_period_s);
  const ActuatorVector start = startup_command(v, c, FlightPhase::kFixedWing, M_PI / 2, ActuatorFeedback());
  actuators.reset(start);
  sensing::SensorSample sample;
  sample.airspeed_valid = true;
  sample.airspeed_mps = 18.0;
  sample.velocity_ned_mps = Eigen::Vector3d(18.0, 0.0, 0.0);
  sample.actuator_count = v.actuator_count();
  int differing = 0;
  for (int k = 0; k < 100; ++k) {
    Wrench desired = Wrench::Zero();
    desired << 6.0, 0.0, -3.0 * std::sin(0.2 * k), 2.0 * std::sin(0.3 * k), 1.0 * std::cos(0.25 * k), 0.3;
    sensing::SensorSample fed = sample;
    for (int i = 0; i < 2 * kRotorCount; ++i) {
      fed.actuator_feedback_valid[static_cast<std::size_t>(i)] = true;
      fed.actuator_feedback[i] = actuators.expected()[i];
    }
    const ActuatorVector a = without.step(desired, FlightPhase::kFixedWing, M_PI / 2, sample, FaultSet()).command;
    const ActuatorVector b = with.step(desired, FlightPhase::kFixedWing, M_PI / 2, fed, FaultSet()).command;
    ASSERT_LT((a - b).cwiseAbs().maxCoeff(), 1e-9) << "step " << k;
    if ((a - actuators.expected()).head<2 * kRotorCount>().cwiseAbs().maxCoeff() > 1e-3) ++differing;
    actuators.step(b);
  }
  EXPECT_GT(differing, 50) << "the commands and the lagged state hardly differ: the test proves nothing";
}

}  // namespace
}  // namespace vtol::allocation
