// What a controller has learnt, across a restart: a controller that takes over a dead one's
// memory holds the hover under a steady push where one that starts from zero drifts until
// its integrator has learnt the push again.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "closed_loop.hpp"
#include "vtol/control/controller_memory.hpp"

namespace vtol::control::test {
namespace {

Mission hover_for_ten_minutes_at(const Eigen::Vector3d& p) {
  return mission_from_yaml("acceptance_radius_m: 1\ncruise_acceptance_radius_m: 20\nwaypoints:\n  - {action: hover, position_ned_m: [" +
                           std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " + std::to_string(p.z()) + "], hold_s: 600}\n");
}

// Largest distance from `p` over the loop's log.
double worst_error_m(const ClosedLoop& loop, const Eigen::Vector3d& p) {
  double worst = 0.0;
  for (const LoopSample& s : loop.log()) worst = std::max(worst, (s.truth.position_ned_m - p).norm());
  return worst;
}

TEST(ControllerMemory, ItsTextReadsBackBitForBit) {
  ControllerMemory i;
  i.rate_radps2 = Eigen::Vector3d(0.1, -2.0 / 3.0, 1e-17);
  i.velocity_ned_mps2 = Eigen::Vector3d(-0.75, 1.0 / 7.0, 0.3);
  i.energy_rate = 0.0123;
  i.balance_rad = -0.2;
  i.side_force_mps2 = 0.55;
  i.navigation = {Eigen::Vector3d(1.0 / 3.0, -4.0, -10.0), Eigen::Vector3d(0.1, 0.2, -0.3), Eigen::Vector3d(0.0, 1e-9, 9.81), 17.5};
  const ControllerMemory j = parse_controller_memory(ConfigNode::parse(to_yaml(i), "integrals.yaml"));
  EXPECT_EQ(j.rate_radps2, i.rate_radps2);
  EXPECT_EQ(j.velocity_ned_mps2, i.velocity_ned_mps2);
  EXPECT_EQ(j.energy_rate, i.energy_rate);
  EXPECT_EQ(j.balance_rad, i.balance_rad);
  EXPECT_EQ(j.side_force_mps2, i.side_force_mps2);
  EXPECT_EQ(j.navigation.position_ned_m, i.navigation.position_ned_m);
  EXPECT_EQ(j.navigation.velocity_ned_mps, i.navigation.velocity_ned_mps);
  EXPECT_EQ(j.navigation.acceleration_ned_mps2, i.navigation.acceleration_ned_mps2);
  EXPECT_EQ(j.navigation.airspeed_mps, i.navigation.airspeed_mps);
}

TEST(ControllerMemory, AMissingOrBadFieldIsAConfigErrorNamingIt) {
  const std::string good = to_yaml(ControllerMemory{});
  for (const auto& [from, to, field] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"energy_rate: 0", "energy_rat: 0", "energy_rat"},
           {"balance_rad: 0", "balance_rad: 1e6", "balance_rad"},
           {"rate_radps2: [0, 0, 0]", "rate_radps2: [0, 0]", "rate_radps2"}}) {
    std::string text = good;
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from << " not in\n" << good;
    text.replace(at, from.size(), to);
    try {
      parse_controller_memory(ConfigNode::parse(text, "integrals.yaml"));
      FAIL() << "accepted: " << to;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  }
}

// Hovers 20 s under a steady 4 N push (the velocity integrator learns it), then a new
// controller takes over from the plant as it is, with or without the dead one's integrals;
// returns the largest position error over the 10 s after the take-over.
double error_after_take_over_m(bool take_over_integrals) {
  const Eigen::Vector3d target(0, 0, -10);
  const Eigen::Vector3d push_n(4.0, -3.0, 0.0);
  ClosedLoop dead(repository_controller_config(), hover_for_ten_minutes_at(target), TestAeroModel{}, state_at(target));
  dead.plant().set_disturbance_force_ned(push_n);
  dead.run_for(20.0);
  const ControllerMemory learnt = dead.controller().memory();
  EXPECT_GT(learnt.velocity_ned_mps2.head<2>().norm(), 0.5) << "the push was not learnt: the test would prove nothing";

  ClosedLoop restarted(repository_controller_config(), hover_for_ten_minutes_at(target), TestAeroModel{}, dead.plant().state());
  restarted.plant().set_disturbance_force_ned(push_n);
  if (take_over_integrals) restarted.controller().restore_memory(parse_controller_memory(ConfigNode::parse(to_yaml(learnt), "i.yaml")), 0.0);
  restarted.run_for(10.0);
  return worst_error_m(restarted, target);
}

TEST(ControllerMemory, ARestartedControllerThatTakesItOverHoldsTheHover) {
  const double taken_over_m = error_after_take_over_m(true);
  const double from_zero_m = error_after_take_over_m(false);
  std::cout << "4 N / 3 N push, 10 s after a restart: worst position error " << taken_over_m << " m with the memory taken over, "
            << from_zero_m << " m from zero\n";
  EXPECT_LT(taken_over_m, 0.05);
  EXPECT_GT(from_zero_m, 3.0 * taken_over_m + 0.05) << "from zero the push should show";
}

}  // namespace
}  // namespace vtol::control::test
