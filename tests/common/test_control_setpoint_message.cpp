// The ControlSetpoint topic's one codec: what the controller writes comes back unchanged, and
// what no core may see (an unknown phase, a non-finite field, an attitude outside its range)
// is refused, for sensing and the judge alike.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vtol/common/control_setpoint_message.hpp"

namespace vtol {
namespace {

ControlSetpoint cruise_setpoint() {
  ControlSetpoint sp;
  sp.phase = FlightPhase::kFixedWing;
  sp.position_ned_m = {120.0, -40.0, -30.0};
  sp.velocity_ned_mps = {17.5, 3.0, -0.5};
  sp.euler_rpy_rad = {0.2, 0.05, -2.9};
  sp.body_rate_radps = {0.01, -0.02, 0.3};
  sp.airspeed_mps = 18.0;
  sp.altitude_m = 30.0;
  return sp;
}

vtol_msg_ControlSetpoint written(const ControlSetpoint& sp) {
  vtol_msg_ControlSetpoint m{};
  to_message(sp, m);
  return m;
}

TEST(ControlSetpointMessage, RoundTripsEveryField) {
  for (int p = 0; p < kFlightPhaseCount; ++p) {
    ControlSetpoint sp = cruise_setpoint();
    sp.phase = static_cast<FlightPhase>(p);
    const std::optional<ControlSetpoint> back = from_message(written(sp));
    ASSERT_TRUE(back.has_value()) << "phase " << p;
    EXPECT_EQ(back->phase, sp.phase);
    EXPECT_EQ(back->position_ned_m, sp.position_ned_m);
    EXPECT_EQ(back->velocity_ned_mps, sp.velocity_ned_mps);
    EXPECT_EQ(back->euler_rpy_rad, sp.euler_rpy_rad);
    EXPECT_EQ(back->body_rate_radps, sp.body_rate_radps);
    EXPECT_EQ(back->airspeed_mps, sp.airspeed_mps);
    EXPECT_EQ(back->altitude_m, sp.altitude_m);
  }
}

TEST(ControlSetpointMessage, RefusesAnUnknownPhase) {
  vtol_msg_ControlSetpoint m = written(cruise_setpoint());
  m.phase = static_cast<vtol_msg_FlightPhase>(static_cast<int>(vtol_msg_PHASE_LANDING) + 1);
  EXPECT_FALSE(from_message(m).has_value());
  m.phase = static_cast<vtol_msg_FlightPhase>(-1);
  EXPECT_FALSE(from_message(m).has_value());
}

TEST(ControlSetpointMessage, RefusesNonFiniteMotionAndAttitudeOutOfRange) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto refused = [](auto&& edit) {
    vtol_msg_ControlSetpoint m = written(cruise_setpoint());
    edit(m);
    return !from_message(m).has_value();
  };
  EXPECT_TRUE(refused([&](vtol_msg_ControlSetpoint& m) { m.velocity_ned_mps[1] = nan; }));
  EXPECT_TRUE(refused([&](vtol_msg_ControlSetpoint& m) { m.euler_rpy_rad[0] = inf; }));
  EXPECT_TRUE(refused([&](vtol_msg_ControlSetpoint& m) { m.body_rate_radps[2] = nan; }));
  EXPECT_TRUE(refused([&](vtol_msg_ControlSetpoint& m) { m.airspeed_mps = -inf; }));
  EXPECT_TRUE(refused([&](vtol_msg_ControlSetpoint& m) { m.euler_rpy_rad[1] = 1.7; }));  // pitch beyond pi/2
  EXPECT_TRUE(refused([&](vtol_msg_ControlSetpoint& m) { m.euler_rpy_rad[2] = 3.3; }));  // yaw beyond pi
  // A waypoint is not a measurement: the codec leaves it to its consumer.
  EXPECT_FALSE(refused([&](vtol_msg_ControlSetpoint& m) { m.position_ned_m[0] = 1e9; }));
}

}  // namespace
}  // namespace vtol
