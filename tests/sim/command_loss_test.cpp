// The plant's rule when ActuatorCommands stop (CommandLossGuard): the last command held for
// hold_s, then the declared failsafe; stale time counted; a fresh command ends it.
#include <gtest/gtest.h>

#include "sim_test_support.hpp"
#include "vtol/sim/command_loss.hpp"

namespace vtol::sim {
namespace {

using test::tiltrotor;

constexpr double kDt_s = 0.004;  // the 250 Hz control period

CommandLossConfig stop_rotors_after(double hold_s) { return {hold_s, 0.1, CommandLossFailsafe::kStopRotors}; }

ActuatorCommand hover_command() {
  TiltrotorPlant plant(tiltrotor(), test::plant_config(), test::hover_at(20.0));
  return plant.command();
}

TEST(CommandLoss, TheLastCommandIsHeldForHoldThenTheRotorsStopAndServosStay) {
  CommandLossGuard guard(stop_rotors_after(1.0), tiltrotor());
  const ActuatorCommand held = hover_command();
  guard.fresh(0.0);
  std::optional<ActuatorCommand> failsafe;
  double failsafe_at_s = -1.0;
  for (int k = 1; k <= 500 && !failsafe; ++k) {
    failsafe = guard.stale(k * kDt_s, held);
    if (failsafe) failsafe_at_s = k * kDt_s;
  }
  ASSERT_TRUE(failsafe) << "no failsafe after 2 s without commands";
  EXPECT_NEAR(failsafe_at_s, 1.0, kDt_s + 1e-9) << "held for hold_s, then the failsafe";
  const auto& v = tiltrotor();
  for (int i = 0; i < v.actuator_count(); ++i) {
    if (v.actuators[i].kind == vehicle::ActuatorKind::kRotorThrust) {
      EXPECT_EQ(failsafe->value[i], v.actuators[i].min) << v.actuators[i].name << " not stopped";
    } else {
      EXPECT_EQ(failsafe->value[i], held.value[i]) << v.actuators[i].name << " moved: servos keep their last position";
    }
  }
  EXPECT_TRUE(guard.failsafe_active());
  EXPECT_FALSE(guard.stale(2.1, held)) << "the failsafe is applied once and stays";
  EXPECT_EQ(guard.losses(), 1);
  EXPECT_NEAR(guard.stale_time_s(), 2.1, 1e-9);
}

TEST(CommandLoss, AFreshCommandEndsTheLossAndReportsItsLength) {
  CommandLossGuard guard(stop_rotors_after(1.0), tiltrotor());
  const ActuatorCommand held = hover_command();
  guard.fresh(10.0);
  bool began = false;
  for (int k = 1; k <= 100; ++k) {  // 0.4 s: a restart gap shorter than the hold
    EXPECT_FALSE(guard.stale(10.0 + k * kDt_s, held)) << "no failsafe within the hold";
    began = began || guard.loss_began();
  }
  EXPECT_TRUE(began) << "0.4 s without commands is a loss (over report_after_s)";
  EXPECT_TRUE(guard.in_loss());
  const auto lasted_s = guard.fresh(10.404);
  ASSERT_TRUE(lasted_s);
  EXPECT_NEAR(*lasted_s, 0.404, 1e-9);
  EXPECT_FALSE(guard.in_loss());
  EXPECT_FALSE(guard.failsafe_active());
  EXPECT_NEAR(guard.longest_loss_s(), 0.404, 1e-9);
  EXPECT_NEAR(guard.stale_time_s(), 0.404, 1e-9);
}

TEST(CommandLoss, JitterBelowTheReportTimeIsStaleTimeButNoLoss) {
  CommandLossGuard guard(stop_rotors_after(1.0), tiltrotor());
  const ActuatorCommand held = hover_command();
  guard.fresh(0.0);
  EXPECT_FALSE(guard.stale(kDt_s, held));
  EXPECT_FALSE(guard.loss_began());
  EXPECT_FALSE(guard.fresh(2 * kDt_s)) << "one late command ends no loss";
  EXPECT_EQ(guard.losses(), 0);
  EXPECT_NEAR(guard.stale_time_s(), 2 * kDt_s, 1e-12);
}

TEST(CommandLoss, BeforeTheFirstCommandThePlantHoldsItsInitialCommandAndCountsNoLoss) {
  CommandLossGuard guard(stop_rotors_after(0.5), tiltrotor());
  const ActuatorCommand held = hover_command();
  for (int k = 0; k < 500; ++k) EXPECT_FALSE(guard.stale(k * kDt_s, held));
  EXPECT_EQ(guard.losses(), 0);
  EXPECT_EQ(guard.stale_time_s(), 0.0);
}

// The age the plant reports with each VehicleState (what the judge measures command gaps
// by): 0 before the first command, the time since the last fresh one, 0 again after one.
TEST(CommandLoss, TheCommandAgeIsTheTimeSinceTheLastFreshCommand) {
  CommandLossGuard guard(stop_rotors_after(1.0), tiltrotor());
  const ActuatorCommand held = hover_command();
  EXPECT_EQ(guard.command_age_s(0.5), 0.0) << "before the first command: the start, no age";
  guard.fresh(1.0);
  EXPECT_NEAR(guard.command_age_s(1.0 + kDt_s), kDt_s, 1e-12);
  for (int k = 1; k <= 50; ++k) guard.stale(1.0 + k * kDt_s, held);
  EXPECT_NEAR(guard.command_age_s(1.2), 0.2, 1e-12);
  guard.fresh(1.2);
  EXPECT_NEAR(guard.command_age_s(1.2), 0.0, 1e-12);
}

TEST(CommandLoss, HoldKeepsHoldingForever) {
  CommandLossGuard guard({0.5, 0.1, CommandLossFailsafe::kHold}, tiltrotor());
  const ActuatorCommand held = hover_command();
  guard.fresh(0.0);
  for (int k = 1; k < 1000; ++k) EXPECT_FALSE(guard.stale(k * kDt_s, held));
  EXPECT_TRUE(guard.failsafe_active());
  EXPECT_EQ(guard.losses(), 1);
}

TEST(CommandLoss, AHoveringVehicleWhoseRotorsAreStoppedFalls) {
  TiltrotorPlant plant(tiltrotor(), test::plant_config(), test::hover_at(20.0));
  CommandLossGuard guard(stop_rotors_after(0.2), tiltrotor());
  guard.fresh(0.0);
  for (int k = 1; k <= 250; ++k) {  // 1 s without commands
    if (const auto failsafe = guard.stale(k * kDt_s, plant.command())) plant.apply_command(*failsafe);
    plant.step_control_period();
  }
  // 0.8 s of free fall less the motors' spin-down: well over 3 m/s down (NED z positive).
  EXPECT_GT(plant.vehicle_state().velocity_ned_mps.z(), 3.0);
}

TEST(CommandLoss, TheRepositoryPlantFileDeclaresTheRule) {
  const CommandLossConfig c = parse_command_loss_config(ConfigNode::load_file(kDefaultPlantFile));
  EXPECT_GT(c.hold_s, c.report_after_s);
  EXPECT_EQ(c.failsafe, CommandLossFailsafe::kStopRotors);
}

TEST(CommandLoss, AnUnknownFailsafeIsAConfigErrorNamingTheField) {
  const ConfigNode root = ConfigNode::parse("command_loss:\n  hold_s: 1.0\n  report_after_s: 0.1\n  failsafe: land\n", "plant.yaml");
  try {
    parse_command_loss_config(root);
    FAIL() << "accepted failsafe: land";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("failsafe"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("plant.yaml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_command_loss_config(ConfigNode::parse("command_loss:\n  hold_s: 1.0\n  failsafe: hold\n  report_after_s: 0.1\n  hold: 2\n", "p")),
               ConfigError);
}

}  // namespace
}  // namespace vtol::sim
