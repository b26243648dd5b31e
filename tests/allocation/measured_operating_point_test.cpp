// The operating point and startup command an allocator builds from measurements: one rule
// for the allocator node and the in-process loop.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "test_support.hpp"
#include "vtol/allocation/measured_operating_point.hpp"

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
  MeasuredAir air;
  air.ground_speed_mps = 17.0;
  const OperatingPoint missing = measured_operating_point(v, model, ActuatorFeedback(), air, previous);
  EXPECT_DOUBLE_EQ(missing.dynamic_pressure_pa, model.dynamic_pressure_pa(17.0));
  air.airspeed_valid = true;
  air.airspeed_mps = 18.0;
  const OperatingPoint measured = measured_operating_point(v, model, ActuatorFeedback(), air, previous);
  EXPECT_DOUBLE_EQ(measured.dynamic_pressure_pa, model.dynamic_pressure_pa(18.0));
  EXPECT_EQ(measured.previous_command, previous);
  for (int r = 0; r < kRotorCount; ++r) {
    EXPECT_EQ(measured.rotor_thrust_n[r], 0.3);  // no feedback: what was commanded
    EXPECT_EQ(measured.tilt_rad[r], 0.3);
  }
}

}  // namespace
}  // namespace vtol::allocation
