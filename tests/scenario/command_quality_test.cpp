// Command quality on synthetic command sequences: each figure against one worked out by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_test_support.hpp"
#include "vtol/scenario/command_quality.hpp"

namespace vtol::scenario::test {
namespace {

constexpr double kDt = 0.004;
constexpr int kSteps = 251;  // 0 .. 1.0 s
const std::uint32_t kAll = (1u << 12) - 1u;

const GroupQuality& group(const PhaseQuality& q, ActuatorGroup g) { return q.groups[static_cast<int>(g)]; }

TEST(CommandQuality, TotalVariationPerSecondSpreadAndLimitShareOfEachGroup) {
  const vehicle::VehicleDescription& v = tiltrotor();
  const int rotor = v.thrust_index(1), tilt = v.tilt_index(2), surface = v.surface_index(0);
  const double surface_min = v.actuators[surface].min;
  CommandQualityMeter meter(v.actuators, 1e-3);
  for (int k = 0; k < kSteps; ++k) {
    plant::ActuatorValues u = hover_command();
    u[rotor] += (k % 2) ? 1.0 : -1.0;                 // +-1 N chatter: 2 N per step
    u[tilt] = 0.1 * k * kDt;                          // a 0.1 rad/s ramp
    u[surface] = k < 125 ? surface_min : 0.0;          // on its stop for 125 of 251 steps
    meter.add(k * kDt, u, kAll);
  }
  const PhaseQuality q = meter.result();
  EXPECT_NEAR(q.start_s, 0.0, 1e-12);
  EXPECT_NEAR(q.end_s, 1.0, 1e-12);
  // 250 steps of 2 N over 1 s; the other rotors hold.
  EXPECT_NEAR(group(q, ActuatorGroup::kRotors).tv_per_s, 500.0, 1e-9);
  EXPECT_NEAR(group(q, ActuatorGroup::kRotors).spread, std::sqrt(1.0 - 1.0 / (kSteps * kSteps)), 1e-9);  // 126 high, 125 low
  EXPECT_NEAR(group(q, ActuatorGroup::kRotors).on_limit_fraction, 0.0, 1e-12);
  EXPECT_NEAR(group(q, ActuatorGroup::kTilts).tv_per_s, 0.1, 1e-9);
  // Uniform over 0..0.1 rad at 251 points: std = 0.1 sqrt((n+1)/(12 (n-1))).
  EXPECT_NEAR(group(q, ActuatorGroup::kTilts).spread, 0.1 * std::sqrt((kSteps + 1.0) / (12.0 * (kSteps - 1.0))), 1e-9);
  // One jump off the stop; 125/251 steps on it.
  EXPECT_NEAR(group(q, ActuatorGroup::kSurfaces).tv_per_s, -surface_min, 1e-9);
  EXPECT_NEAR(group(q, ActuatorGroup::kSurfaces).on_limit_fraction, 125.0 / kSteps, 1e-12);
}

// Rotor 0 stopped (on its 0 N limit) and tilt 0 chattering +-0.3 rad, judged with `mask`.
PhaseQuality stopped_rotor_phase(std::uint32_t mask) {
  const vehicle::VehicleDescription& v = tiltrotor();
  CommandQualityMeter meter(v.actuators, 1e-3);
  for (int k = 0; k < kSteps; ++k) {
    plant::ActuatorValues u = hover_command();
    u[v.thrust_index(0)] = 0.0;
    u[v.tilt_index(0)] = (k % 2) ? 0.3 : -0.3;
    meter.add(k * kDt, u, mask);
  }
  return meter.result();
}

TEST(CommandQuality, AnActuatorOutsideTheMaskCountsInNothing) {
  const vehicle::VehicleDescription& v = tiltrotor();
  const PhaseQuality q = stopped_rotor_phase(kAll & ~(1u << v.thrust_index(0)) & ~(1u << v.tilt_index(0)));
  EXPECT_EQ(group(q, ActuatorGroup::kRotors).tv_per_s, 0.0);
  EXPECT_EQ(group(q, ActuatorGroup::kRotors).on_limit_fraction, 0.0);
  EXPECT_EQ(group(q, ActuatorGroup::kTilts).tv_per_s, 0.0);
  EXPECT_EQ(group(q, ActuatorGroup::kTilts).spread, 0.0);
  // Judged, the same commands show.
  const PhaseQuality all = stopped_rotor_phase(kAll);
  EXPECT_NEAR(group(all, ActuatorGroup::kTilts).tv_per_s, 0.6 * 250, 1e-9);
  EXPECT_EQ(group(all, ActuatorGroup::kRotors).on_limit_fraction, 1.0);
}

TEST(CommandQuality, NoSamplesIsNotANumber) {
  const PhaseQuality q = CommandQualityMeter(tiltrotor().actuators, 1e-3).result();
  EXPECT_TRUE(std::isnan(q.start_s));
  for (const GroupQuality& g : q.groups) {
    EXPECT_TRUE(std::isnan(g.tv_per_s));
    EXPECT_TRUE(std::isnan(g.spread));
    EXPECT_TRUE(std::isnan(g.on_limit_fraction));
  }
}

}  // namespace
}  // namespace vtol::scenario::test
