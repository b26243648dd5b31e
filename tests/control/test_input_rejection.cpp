// Bad sensor input never reaches the wrench: NaN/inf anywhere, a non-unit quaternion, a
// negative airspeed or a lost GNSS fix are rejected and counted, the last good output is
// held, and control resumes when good samples return.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "closed_loop.hpp"

namespace vtol::control::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

Mission hover_mission() {
  return mission_from_yaml(R"(
acceptance_radius_m: 0.5
cruise_acceptance_radius_m: 20
waypoints:
  - {action: hover, position_ned_m: [0, 0, -10], hold_s: 600}
)");
}

bool output_equal(const ControllerOutput& a, const ControllerOutput& b) {
  return a.wrench.phase == b.wrench.phase && a.wrench.force_body_n == b.wrench.force_body_n &&
         a.wrench.moment_body_nm == b.wrench.moment_body_nm && a.wrench.tilt_trim_rad == b.wrench.tilt_trim_rad &&
         a.setpoint.position_ned_m == b.setpoint.position_ned_m && a.setpoint.euler_rpy_rad == b.setpoint.euler_rpy_rad &&
         a.setpoint.body_rate_radps == b.setpoint.body_rate_radps;
}

bool output_finite(const ControllerOutput& o) {
  return o.wrench.force_body_n.allFinite() && o.wrench.moment_body_nm.allFinite() && std::isfinite(o.wrench.tilt_trim_rad) &&
         o.setpoint.position_ned_m.allFinite() && o.setpoint.velocity_ned_mps.allFinite() &&
         o.setpoint.euler_rpy_rad.allFinite() && o.setpoint.body_rate_radps.allFinite() &&
         std::isfinite(o.setpoint.airspeed_mps) && std::isfinite(o.setpoint.altitude_m);
}

struct Corruption {
  std::string name;
  std::function<void(SensorEstimate&)> apply;
  SampleVerdict verdict;
};

std::vector<Corruption> corruptions() {
  return {
      {"position NaN", [](SensorEstimate& s) { s.position_ned_m.y() = kNaN; }, SampleVerdict::kNonFinite},
      {"velocity NaN", [](SensorEstimate& s) { s.velocity_ned_mps.z() = kNaN; }, SampleVerdict::kNonFinite},
      {"quaternion NaN", [](SensorEstimate& s) { s.attitude_q_wxyz(0) = kNaN; }, SampleVerdict::kNonFinite},
      {"gyro NaN", [](SensorEstimate& s) { s.gyro_body_radps.x() = kNaN; }, SampleVerdict::kNonFinite},
      {"accel inf", [](SensorEstimate& s) { s.accel_body_mps2.z() = -kInf; }, SampleVerdict::kNonFinite},
      {"euler NaN", [](SensorEstimate& s) { s.euler_rpy_rad.y() = kNaN; }, SampleVerdict::kNonFinite},
      {"airspeed NaN", [](SensorEstimate& s) { s.airspeed_mps = kNaN; }, SampleVerdict::kNonFinite},
      {"quaternion not unit", [](SensorEstimate& s) { s.attitude_q_wxyz *= 1.5; }, SampleVerdict::kBadQuaternion},
      {"quaternion zero", [](SensorEstimate& s) { s.attitude_q_wxyz.setZero(); }, SampleVerdict::kBadQuaternion},
      {"negative airspeed", [](SensorEstimate& s) { s.airspeed_mps = -3.0; }, SampleVerdict::kBadAirspeed},
      {"GNSS lost", [](SensorEstimate& s) { s.gnss_valid = false; }, SampleVerdict::kNoGnss},
  };
}

TEST(InputRejection, EveryKindOfBadSampleIsRejectedCountedAndTheLastGoodOutputHeld) {
  ClosedLoop loop(repository_controller_config(), hover_mission(), TestAeroModel{}, state_at({0.3, -0.2, -10.5}));
  loop.run_for(1.0);  // moving towards the setpoint: outputs change step to step
  for (const Corruption& c : corruptions()) {
    const ControllerStatus before = loop.controller().status();
    const ControllerOutput held = loop.controller().output();
    loop.corrupt = c.apply;
    loop.step();
    const ControllerStatus& after = loop.controller().status();
    const ControllerOutput& out = loop.controller().output();
    EXPECT_TRUE(output_finite(out)) << c.name;
    EXPECT_TRUE(output_equal(out, held)) << c.name << ": the held output changed";
    EXPECT_EQ(after.samples_rejected, before.samples_rejected + 1) << c.name;
    EXPECT_EQ(after.samples_accepted, before.samples_accepted) << c.name;
    const auto v = static_cast<std::size_t>(c.verdict);
    EXPECT_EQ(after.rejected_by_verdict[v], before.rejected_by_verdict[v] + 1) << c.name;
    EXPECT_EQ(after.last_rejection, c.verdict) << c.name;
    loop.corrupt = nullptr;
    loop.step();  // a good sample: accepted, control moves on
    EXPECT_EQ(loop.controller().status().consecutive_rejections, 0u) << c.name;
    EXPECT_FALSE(output_equal(loop.controller().output(), held)) << c.name << ": control did not resume";
  }
  EXPECT_EQ(loop.controller().status().samples_rejected, corruptions().size());
  EXPECT_EQ(loop.controller().status().outputs_withheld, 0u);
}

TEST(InputRejection, A200msNaNDropoutInHoverIsRiddenOutOnTheHeldWrench) {
  // 50 consecutive NaN samples at 250 Hz while hovering on the setpoint: the held hover
  // wrench keeps the vehicle within a few centimetres and control recovers.
  ClosedLoop loop(repository_controller_config(), hover_mission(), TestAeroModel{}, state_at({0, 0, -10}));
  loop.run_for(2.0);
  int bad = 50;
  loop.corrupt = [&bad](SensorEstimate& s) {
    if (bad-- > 0) s.position_ned_m.x() = kNaN;
  };
  double worst = 0.0;
  loop.run_until(
      [&](const LoopSample& row) {
        EXPECT_TRUE(output_finite(row.output));
        worst = std::max(worst, (row.truth.position_ned_m - Eigen::Vector3d(0, 0, -10)).norm());
        return false;
      },
      3.0);
  EXPECT_EQ(loop.controller().status().rejected_by_verdict[static_cast<std::size_t>(SampleVerdict::kNonFinite)], 50u);
  EXPECT_LT(worst, 0.05);
  EXPECT_LT((loop.plant().state().position_ned_m - Eigen::Vector3d(0, 0, -10)).norm(), 0.01);
}

TEST(InputRejection, NoOutputBeforeTheFirstGoodSampleIsMotorsIdleOnTheGround) {
  const auto& vehicle = repository_vehicle();
  FlightController controller(repository_controller_config(), vehicle, hover_mission());
  SensorEstimate s;
  s.gnss_valid = true;
  s.position_ned_m.x() = kNaN;
  const ControllerOutput& out = controller.step(s);
  EXPECT_EQ(out.wrench.phase, FlightPhase::kGround);
  EXPECT_EQ(out.wrench.force_body_n.norm(), 0.0);
  EXPECT_EQ(out.wrench.moment_body_nm.norm(), 0.0);
  EXPECT_EQ(controller.status().samples_rejected, 1u);
}

TEST(InputRejection, AnInvalidAirspeedIsReplacedByGroundSpeedNotRejected) {
  const auto& vehicle = repository_vehicle();
  const Mission m = mission_from_yaml(R"(
acceptance_radius_m: 1
cruise_acceptance_radius_m: 20
waypoints:
  - {action: cruise, position_ned_m: [3000, 0, -30]}
)");
  TestAeroModel aero;
  aero.enabled = true;
  ClosedLoop loop(repository_controller_config(), m, aero, state_at({0, 0, -30}, 0.0, 18.0));
  loop.corrupt = [](SensorEstimate& s) {
    s.airspeed_valid = false;
    s.airspeed_mps = kNaN;  // ignored when flagged invalid
  };
  loop.run_for(20.0);
  const ControllerStatus& st = loop.controller().status();
  EXPECT_EQ(st.samples_rejected, 0u);
  EXPECT_EQ(st.airspeed_substituted, st.samples_accepted);
  EXPECT_NEAR(loop.plant().state().velocity_ned_mps.norm(), vehicle.envelope.cruise_airspeed_mps, 0.3);
}

}  // namespace
}  // namespace vtol::control::test
