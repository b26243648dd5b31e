// The tilt of an idle rotor turns to where its thrust would cut the unmet wrench
// (vtol/allocation/idle_tilt_aim.hpp): the back-transition with a front tilt locked forward,
// where the linearised problem alone leaves a rear rotor idle and pointing forward.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_support.hpp"
#include "vtol/allocation/idle_tilt_aim.hpp"

namespace vtol::allocation {
namespace {

using namespace testing;

constexpr int kFrontRight = 0, kRearLeft = 1, kFrontLeft = 2, kRearRight = 3;  // config/vehicle/tiltrotor.yaml order

// Back-transition at 7 m/s, the front-left tilt locked at 0.71 rad (41 deg forward) and
// known: the state a flight reached (cruise_tilt_front_left_locklo of the coverage matrix at
// 30 s). The rear-left rotor idle at the schedule's tilt trim of 0.575 rad, the other three
// carrying the vehicle, the surfaces on their stops; the controller asks to brake (-13.5 N),
// to hold height (-38.2 N) and for the pitch and yaw moments of its attitude loop. Each step
// linearises about the last command.
struct StrandedRun {
  double rear_left_tilt_rad = 0.0;
  double rear_left_thrust_n = 0.0;
  double force_x_error_n = 0.0;  // last step, achieved - asked
  double force_z_error_n = 0.0;
};

StrandedRun fly_stranded(const AllocationConfig& config, int steps) {
  const vehicle::VehicleDescription& v = test_vehicle();
  ScriptedClock clock;
  Allocator allocator(v, config, clock, SolverKind::kIpopt);
  FaultSet locked;
  locked.add({v.tilt_index(kFrontLeft), FaultKind::kLock, 0.71});
  const double q_pa = allocator.model().dynamic_pressure_pa(7.0);
  ActuatorVector command = ActuatorVector::Zero();
  const double thrust_n[kRotorCount] = {9.12, 0.0, 9.07, 12.52};
  const double tilt_rad[kRotorCount] = {-0.341, 0.575, 0.7069, 0.6005};
  for (int r = 0; r < kRotorCount; ++r) {
    command[v.thrust_index(r)] = thrust_n[r];
    command[v.tilt_index(r)] = tilt_rad[r];
  }
  for (int s = 0; s < kSurfaceCount; ++s) command[v.surface_index(s)] = v.actuators[v.surface_index(s)].max;
  Wrench desired;
  desired << -13.47, 0.0, -38.21, 0.064, 0.721, -0.626;
  StrandedRun run;
  for (int step = 0; step < steps; ++step) {
    AllocationRequest request;
    request.phase = FlightPhase::kTransitionToMultirotor;
    request.tilt_trim_rad = 0.575;
    request.operating_point = operating_point_at(command, q_pa);
    request.desired_wrench_body = desired;
    const AllocationResult& result = allocator.allocate(request, locked);
    command = result.command;
    run.force_x_error_n = result.status.achieved_wrench[0] - desired[0];
    run.force_z_error_n = result.status.achieved_wrench[2] - desired[2];
  }
  run.rear_left_tilt_rad = command[v.tilt_index(kRearLeft)];
  run.rear_left_thrust_n = command[v.thrust_index(kRearLeft)];
  return run;
}

TEST(IdleTiltAim, AStrandedRotorTurnsBackAndBrakesWhereTheLinearisedProblemAloneLeavesItIdle) {
  const AllocationConfig config = test_config();
  ASSERT_TRUE(config.idle_tilt_aim[static_cast<std::size_t>(FlightPhase::kTransitionToMultirotor)]);
  const StrandedRun aimed = fly_stranded(config, 500);  // 2 s
  AllocationConfig off = config;
  off.idle_tilt_aim.fill(false);
  const StrandedRun stranded = fly_stranded(off, 500);
  std::printf("rear-left rotor after 2 s: tilt %.2f / %.2f rad, thrust %.1f / %.1f N; Fx error %.1f / %.1f N, Fz %.1f / %.1f N (aimed / not)\n",
              aimed.rear_left_tilt_rad, stranded.rear_left_tilt_rad, aimed.rear_left_thrust_n, stranded.rear_left_thrust_n,
              aimed.force_x_error_n, stranded.force_x_error_n, aimed.force_z_error_n, stranded.force_z_error_n);
  // Without the aim: idle, pointing forward, braking and heave force unmet (measured 20.6 N
  // and 12.7 N).
  EXPECT_LT(stranded.rear_left_thrust_n, 0.5);
  EXPECT_GT(stranded.rear_left_tilt_rad, 0.4);
  EXPECT_GT(std::abs(stranded.force_x_error_n), 15.0);
  EXPECT_GT(std::abs(stranded.force_z_error_n), 10.0);
  // With it: turned back of vertical and carrying thrust; the heave force met, the braking
  // force but for what the saturated pitch moment (surfaces on their stops) takes (3.4 N).
  EXPECT_LT(aimed.rear_left_tilt_rad, 0.0);
  EXPECT_GT(aimed.rear_left_thrust_n, 5.0);
  EXPECT_LT(std::abs(aimed.force_x_error_n), 5.0);
  EXPECT_LT(std::abs(aimed.force_z_error_n), 1.0);
}

// The aim itself, on a solved problem: nothing after a met wrench, nothing while every rotor
// idles, and otherwise the tilt within the servo's range that maximises lambda' g(t).
TEST(IdleTiltAim, AimsOnlyAfterASaturatedStepAndOnlyARotorStrandedBesideWorkingOnes) {
  const vehicle::VehicleDescription& v = test_vehicle();
  const vehicle::EffectivenessModel model(v);
  const AllocationConfig config = test_config();
  const FlightPhase phase = FlightPhase::kTransitionToMultirotor;
  ActuatorVector command = ActuatorVector::Zero();
  for (int r = 0; r < kRotorCount; ++r) {
    command[v.thrust_index(r)] = r == kRearLeft ? 0.0 : 8.0;
    command[v.tilt_index(r)] = 0.55;
  }
  AllocationRequest request;
  request.phase = phase;
  request.tilt_trim_rad = 0.55;
  request.operating_point = operating_point_at(command, model.dynamic_pressure_pa(7.0));

  // The wrench the command makes, plus an unmet braking force of 10 N.
  AllocationProblem p = problem_for(config, request, {});
  const ActuatorVector x_command = command.cwiseQuotient(p.range);
  request.desired_wrench_body = p.linear_wrench(command);
  p = problem_for(config, request, {});
  EXPECT_FALSE(aim_idle_tilts(v, model, config, phase, p, x_command).aimed[kRearLeft]) << "met wrench";

  request.desired_wrench_body[0] -= 10.0;
  p = problem_for(config, request, {});
  const TiltTrimOverride aim = aim_idle_tilts(v, model, config, phase, p, x_command);
  ASSERT_TRUE(aim.aimed[kRearLeft]);
  for (int r : {kFrontRight, kFrontLeft, kRearRight}) EXPECT_FALSE(aim.aimed[r]) << "rotor " << r << " works";
  // Braking alone (the moments of one newton along the rotor weigh little at these weights):
  // the rotor's thrust points aft, to the servo's aft stop.
  const double aft_stop_rad = v.actuators[v.tilt_index(kRearLeft)].min;
  EXPECT_NEAR(aim.tilt_rad[kRearLeft], aft_stop_rad, 1e-9);
  // The same unmet force with every rotor idle: the wing flies the schedule.
  ActuatorVector all_idle = x_command;
  for (int r = 0; r < kRotorCount; ++r) all_idle[v.thrust_index(r)] = 0.0;
  EXPECT_FALSE(aim_idle_tilts(v, model, config, phase, p, all_idle).aimed[kRearLeft]);
  // Not in a phase the config leaves out (rotor-borne: the idle tilt is held).
  EXPECT_FALSE(aim_idle_tilts(v, model, config, FlightPhase::kMultirotor, p, x_command).aimed[kRearLeft]);
}

}  // namespace
}  // namespace vtol::allocation
