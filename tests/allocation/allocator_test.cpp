// The allocator's per-step behaviour: reachable wrenches are met with every failure, failed
// actuators are out of the problem and their wrench is compensated, priorities hold when
// saturated, deadlines and bad input are handled and counted.
#include <gtest/gtest.h>
#include <cstdio>
#include <utility>

#include "test_support.hpp"

namespace vtol::allocation {
namespace {

using namespace testing;

class AllocatorTest : public ::testing::Test {
 protected:
  const vehicle::VehicleDescription& v_ = test_vehicle();
  AllocationConfig config_ = test_config();
  ScriptedClock clock_;
  std::vector<ReferenceOperatingPoint> points_ = reference_operating_points(v_);
};

// For each solver that solves the constrained problem: at hover, transition and cruise,
// healthy and with each single failure, a wrench some command in the window produces is
// produced (by the model the solver uses).
// The change weights are the rotor-borne ones in every phase: the wing-borne tilts' (1e5)
// prices a tilt's step like a 1e-4 wrench error, and the optimum trades the two (ipopt_nlp,
// cruise, locked elevator: 1.1e-4).
TEST_F(AllocatorTest, ReachableWrenchIsAchievedHealthyAndWithEachSingleFailure) {
  std::mt19937 rng(17);
  AllocationConfig config = config_;
  config.change_weight.fill(config_.change_weight[static_cast<int>(FlightPhase::kMultirotor)]);
  for (SolverKind kind : {SolverKind::kIpopt, SolverKind::kActiveSet, SolverKind::kIpoptNlp}) {
    Allocator allocator(v_, config, clock_, kind);
    for (const ReferenceOperatingPoint& point : points_) {
      for (const FaultCase& fault_case : single_failure_cases(v_, point)) {
        for (int draw = 0; draw < 3; ++draw) {
          AllocationRequest request = request_at(point, point.command, Wrench::Zero());
          const AllocationProblem p = problem_for(config, request, fault_case.faults);
          const ActuatorVector target = random_command_in_window(p, rng, 0.6);
          request.desired_wrench_body = allocator.model().wrench(p.physical_command(target), p.dynamic_pressure_pa, p.efficiency);
          if (kind != SolverKind::kIpoptNlp) request.desired_wrench_body = p.linear_wrench(target);
          const AllocationResult& r = allocator.allocate(request, fault_case.faults);
          const std::string where = std::string(solver_name(kind)) + " " + point.name + " " + fault_case.name;
          EXPECT_EQ(r.status.outcome, SolveOutcome::kOptimal) << where << ": " << outcome_name(r.status.outcome);
          // The linearised solvers' model is the problem of their last pass (re-linearised
          // about the first solution when it moved far from the linearisation point).
          const Wrench produced = kind == SolverKind::kIpoptNlp ? p.exact_wrench(r.command)
                                                                : allocator.last_problem().linear_wrench(r.command);
          EXPECT_LT(normalised_error(p, produced, request.desired_wrench_body), config_.saturation_tolerance) << where;
          EXPECT_LT(normalised_error(p, produced, r.status.achieved_wrench), 1e-12) << where;
        }
      }
    }
  }
}

TEST_F(AllocatorTest, LockedElevatorMomentIsCancelledByTheOtherActuators) {
  const ReferenceOperatingPoint& cruise = points_[2];
  const int elevator = v_.actuator_index("elevator");
  // Small enough for the ailerons and tilts to cancel at cruise (larger locks saturate).
  const double stuck_rad = 0.1 * v_.actuators[elevator].max;
  FaultSet locked;
  locked.add({elevator, FaultKind::kLock, stuck_rad});
  // Ask for what the vehicle gives at the operating point (surfaces neutral).
  const Wrench desired = vehicle::EffectivenessModel(v_).wrench(cruise.command, cruise.dynamic_pressure_pa);
  Allocator allocator(v_, config_, clock_, SolverKind::kIpopt);
  ActuatorVector previous = cruise.command;
  AllocationResult r;
  // The tilts carry part of the trim; wing-borne they move for a lasting need at the pace
  // their change weight allows (the wrench is met within 75 steps, 0.3 s).
  for (int step = 0; step < 100; ++step) {
    r = allocator.allocate(request_at(cruise, previous, desired), locked);
    previous = r.command;
  }
  EXPECT_EQ(r.status.outcome, SolveOutcome::kOptimal) << "achieved " << r.status.achieved_wrench.transpose()
                                                      << " desired " << desired.transpose() << " command "
                                                      << r.command.transpose();
  // The stuck elevator's pitching moment is there in the physics ...
  ActuatorVector elevator_only = ActuatorVector::Zero();
  elevator_only[elevator] = stuck_rad;
  const double elevator_pitch_nm = allocator.model().wrench(elevator_only, cruise.dynamic_pressure_pa)[4];
  ASSERT_GT(std::abs(elevator_pitch_nm), 0.1) << "the lock must matter for this test to mean anything";
  // ... and the others cancel it: the total with the elevator at its stuck angle is the setpoint.
  const ActuatorVector physical = allocator.last_problem().physical_command(r.command);
  EXPECT_DOUBLE_EQ(physical[elevator], stuck_rad);
  const Wrench total = allocator.model().wrench(physical, cruise.dynamic_pressure_pa);
  EXPECT_NEAR(total[4], desired[4], 1e-3 * std::abs(elevator_pitch_nm));
  ActuatorVector others = physical;
  others[elevator] = 0.0;
  const double others_pitch_nm = allocator.model().wrench(others, cruise.dynamic_pressure_pa)[4] - desired[4];
  EXPECT_NEAR(others_pitch_nm, -elevator_pitch_nm, 0.01 * std::abs(elevator_pitch_nm));
  EXPECT_EQ(r.status.failed_mask, 1u << elevator);
}

TEST_F(AllocatorTest, RemovedActuatorsAreNeverCommanded) {
  std::mt19937 rng(23);
  std::normal_distribution<double> normal;
  for (SolverKind kind : {SolverKind::kIpopt, SolverKind::kActiveSet, SolverKind::kPseudoInverse,
                          SolverKind::kLeastNorm, SolverKind::kIpoptNlp}) {
    Allocator allocator(v_, config_, clock_, kind);
    for (const ReferenceOperatingPoint& point : points_) {
      for (const FaultCase& fault_case : single_failure_cases(v_, point)) {
        if (fault_case.faults.count == 0) continue;
        const FaultEffect effect = fault_effect(v_, fault_case.faults, config_.lost_rotor_tilt_rad, config_.surface_trim_rad);
        ActuatorVector previous = point.command;
        for (int step = 0; step < 4; ++step) {
          Wrench desired = Wrench::NullaryExpr([&] { return 20.0 * normal(rng); });
          const AllocationRequest request = request_at(point, previous, desired);
          const AllocationProblem p = problem_for(config_, request, fault_case.faults);
          const AllocationResult& r = allocator.allocate(request, fault_case.faults);
          for (int i = 0; i < kActuatorCount; ++i) {
            if (effect.removed_mask & (1u << i)) {
              // Parked: moving to its park value at the rate limit, whatever was asked.
              EXPECT_DOUBLE_EQ(r.command[i], p.command(p.lo)[i]) << solver_name(kind) << " " << fault_case.name;
            }
          }
          EXPECT_EQ(r.status.failed_mask, effect.removed_mask);
          previous = r.command;
        }
      }
    }
  }
}

TEST_F(AllocatorTest, ALostMotorIsCommandedZeroThrustAndItsTiltGoesToZeroAtTheRateLimit) {
  const ReferenceOperatingPoint& cruise = points_[2];  // tilts at 90 deg
  const int rotor = 3;
  FaultSet lost;
  lost.add({v_.thrust_index(rotor), FaultKind::kLoss, 0.0});
  Allocator allocator(v_, config_, clock_, SolverKind::kIpopt);
  ActuatorVector previous = cruise.command;
  const double step_rad = v_.actuators[v_.tilt_index(rotor)].rate_limit_per_s * config_.control_period_s;
  for (int step = 0; step < 400; ++step) {
    const AllocationResult& r = allocator.allocate(request_at(cruise, previous, Wrench::Zero()), lost);
    EXPECT_EQ(r.command[v_.thrust_index(rotor)], 0.0);
    const double expected_tilt = std::max(0.0, previous[v_.tilt_index(rotor)] - step_rad);
    EXPECT_NEAR(r.command[v_.tilt_index(rotor)], expected_tilt, 1e-12) << "step " << step;
    previous = r.command;
  }
  EXPECT_EQ(previous[v_.tilt_index(rotor)], 0.0);
}

// A setpoint that needs the rotors far from the measured state (the linearisation point):
// one linearised solve meets it in its linear model only; re-linearising about the solution
// brings the exact wrench of the command closer to the setpoint, and the status reports the
// model of the last pass.
TEST_F(AllocatorTest, RelinearisationBringsTheExactWrenchCloserToTheSetpoint) {
  const ReferenceOperatingPoint& transition = points_[1];
  AllocationConfig single = config_;
  single.relinearisation_passes = 0;
  std::mt19937 rng(41);
  int improved = 0, relinearised = 0;
  const int draws = 20;
  for (int draw = 0; draw < draws; ++draw) {
    AllocationRequest request = request_at(transition, transition.command, Wrench::Zero());
    const AllocationProblem p = problem_for(config_, request, {});
    // A reachable wrench of the exact model, from a command well inside the window.
    const ActuatorVector target = random_command_in_window(p, rng, 0.9);
    request.desired_wrench_body = p.exact_wrench(p.physical_command(target));
    double exact_error[2];
    int k = 0;
    for (const AllocationConfig* c : {&single, &config_}) {
      Allocator allocator(v_, *c, clock_, SolverKind::kActiveSet);
      const AllocationResult& r = allocator.allocate(request, {});
      ASSERT_NE(r.status.outcome, SolveOutcome::kFailed);
      exact_error[k++] = normalised_error(p, p.exact_wrench(r.command), request.desired_wrench_body);
      EXPECT_LT(normalised_error(p, allocator.last_problem().linear_wrench(r.command), r.status.achieved_wrench), 1e-12);
      if (c == &single) {
        EXPECT_EQ(r.status.linearisations, 1);
      } else {
        EXPECT_LE(r.status.linearisations, 1 + config_.relinearisation_passes);
        relinearised += r.status.linearisations > 1;
      }
    }
    improved += exact_error[1] < exact_error[0];
  }
  EXPECT_GE(relinearised, draws / 2) << "setpoints this far from the operating point should be re-linearised";
  EXPECT_GE(improved, relinearised * 9 / 10) << "re-linearising should bring the exact wrench closer";
}

TEST_F(AllocatorTest, PartialLossAndSeveralSimultaneousFailuresAreCompensated) {
  const ReferenceOperatingPoint& transition = points_[1];
  FaultSet faults;
  faults.add({v_.thrust_index(0), FaultKind::kLoss, 0.5});
  faults.add({v_.actuator_index("elevator"), FaultKind::kLock, 0.2});
  faults.add({v_.actuator_index("aileron_left"), FaultKind::kLock, -0.1});
  faults.add({v_.tilt_index(2), FaultKind::kLock, transition.command[v_.tilt_index(2)]});
  ASSERT_TRUE(validate_fault_set(v_, faults).valid);
  std::mt19937 rng(29);
  for (SolverKind kind : {SolverKind::kIpopt, SolverKind::kActiveSet}) {
    Allocator allocator(v_, config_, clock_, kind);
    for (int draw = 0; draw < 10; ++draw) {
      AllocationRequest request = request_at(transition, transition.command, Wrench::Zero());
      const AllocationProblem p = problem_for(config_, request, faults);
      request.desired_wrench_body = p.linear_wrench(random_command_in_window(p, rng, 0.6));
      const AllocationResult& r = allocator.allocate(request, faults);
      EXPECT_EQ(r.status.outcome, SolveOutcome::kOptimal) << solver_name(kind);
      EXPECT_LT(normalised_error(p, allocator.last_problem().linear_wrench(r.command), request.desired_wrench_body),
                config_.saturation_tolerance);
      EXPECT_EQ(r.status.failed_mask, p.removed_mask);
      EXPECT_EQ(__builtin_popcount(p.removed_mask), 3) << "the half-efficient rotor stays allocated";
    }
  }
  // The half-efficient rotor's column is halved: its thrust buys half the wrench.
  const AllocationProblem p = problem_for(config_, request_at(transition, transition.command, Wrench::Zero()), faults);
  const vehicle::EffectivenessMatrix healthy = vehicle::EffectivenessModel(v_).matrix(p.physical_command(transition.command), p.dynamic_pressure_pa);
  EXPECT_LT((p.b.col(v_.thrust_index(0)) - 0.5 * healthy.col(v_.thrust_index(0))).norm(), 1e-12);
}

TEST_F(AllocatorTest, WhenSaturatedAttitudeComesBeforeThrust) {
  // More climb than all rotors can give, plus a roll moment they can: the moment is met,
  // the thrust deficit is taken. With equal priorities the roll moment suffers more.
  const ReferenceOperatingPoint& hover = points_[0];
  double max_lift_n = 0.0;
  for (int r = 0; r < kRotorCount; ++r) max_lift_n += v_.actuators[v_.thrust_index(r)].max;
  Wrench desired;
  desired << 0.0, 0.0, -1.3 * max_lift_n, 2.0, 0.0, 0.0;
  AllocationConfig equal = config_;
  equal.axis_priority = {1, 1, 1, 1, 1, 1};
  double roll_error[2];
  int k = 0;
  for (const AllocationConfig* c : {&config_, &equal}) {
    Allocator allocator(v_, *c, clock_, SolverKind::kActiveSet);
    ActuatorVector previous = hover.command;
    AllocationResult r;
    for (int step = 0; step < 30; ++step) {
      r = allocator.allocate(request_at(hover, previous, desired), {});
      previous = r.command;
    }
    EXPECT_EQ(r.status.outcome, SolveOutcome::kSaturated);
    roll_error[k++] = std::abs(r.status.achieved_wrench[3] - desired[3]);
    if (c == &config_) {
      EXPECT_LT(roll_error[0], 0.02 * std::abs(desired[3]));
      EXPECT_LT(r.status.achieved_wrench[2], -0.95 * max_lift_n) << "still climbing with nearly all it has";
      EXPECT_NE(r.status.active_bounds_mask, 0u);
    }
  }
  EXPECT_LT(roll_error[0], 0.2 * roll_error[1]);
}

// Front-right motor lost in hover (its diagonal partner near 0 N), a moment about that
// diagonal asked of alternating sign, as sensor noise or a gust asks it: one sign only the
// stopped partner could give, so every other step saturates. In still air (0.3 m/s) the
// surfaces make almost no wrench; the partner's tilt none while it is at 0 N. Over the last
// 200 of 400 steps: the largest deflection of a surface from neutral, the total variation of
// the surfaces and that of the partner's tilt.
struct WeakActuatorMotion {
  double surface_rad = 0.0, surface_tv_rad = 0.0, tilt_tv_rad = 0.0;
};
WeakActuatorMotion weak_actuators_under_saturation(const AllocationConfig& config, double airspeed_mps = 0.3) {
  const vehicle::VehicleDescription& v = test_vehicle();
  ScriptedClock clock;
  ReferenceOperatingPoint hover = reference_operating_points(v)[0];
  hover.dynamic_pressure_pa = vehicle::EffectivenessModel(v).dynamic_pressure_pa(airspeed_mps);
  FaultSet lost;
  lost.add({v.thrust_index(0), FaultKind::kLoss, 0.0});
  Allocator allocator(v, config, clock, SolverKind::kIpopt);
  ActuatorVector previous = hover.command;
  WeakActuatorMotion motion;
  for (int step = 0; step < 400; ++step) {
    const double m = step % 2 ? 0.2 : -0.2;  // Nm about the diagonal (x - y)
    Wrench desired;
    desired << 0.0, 0.0, -v.weight_n(), m, -m, 0.0;
    const AllocationResult& r = allocator.allocate(request_at(hover, previous, desired), lost);
    if (step >= 200) {
      for (int s = 0; s < kSurfaceCount; ++s) {
        const int i = v.surface_index(s);
        motion.surface_rad = std::max(motion.surface_rad, std::abs(r.command[i]));
        motion.surface_tv_rad += std::abs(r.command[i] - previous[i]);
      }
      motion.tilt_tv_rad += std::abs(r.command[v.tilt_index(1)] - previous[v.tilt_index(1)]);
    }
    previous = r.command;
  }
  return motion;
}

TEST_F(AllocatorTest, ActuatorsWithoutAuthorityHoldTheirTrimWhenAnAxisSaturates) {
  const WeakActuatorMotion held = weak_actuators_under_saturation(config_);
  EXPECT_LT(held.surface_rad, 1e-3);
  EXPECT_LT(held.tilt_tv_rad, 0.05);
  // Without the hold the saturated axis drives the surfaces to a stop.
  AllocationConfig no_hold = config_;
  no_hold.surface_authority.fill(0.0);
  no_hold.idle_thrust_fraction = 0.0;
  const WeakActuatorMotion free = weak_actuators_under_saturation(no_hold);
  EXPECT_GT(free.surface_rad, 0.1);
  EXPECT_GT(free.tilt_tv_rad, 0.2);
  std::printf("surfaces %.2g / %.2g rad, partner tilt TV %.2g / %.2g rad (hold / none)\n", held.surface_rad,
              free.surface_rad, held.tilt_tv_rad, free.tilt_tv_rad);
}

// The same in a 6 m/s wind, where the surfaces have some authority (below the threshold): the
// saturation may use them, but they do not follow it step to step. Measured: 2.2 rad of
// total variation over the 200 steps (0.011 rad a step at a 0.058 rad deflection), 13.3 rad
// without the change hold (the whole 0.064 rad deflection every step).
TEST_F(AllocatorTest, WeakSurfacesInAWindDoNotSwingWithASaturationThatComesAndGoes) {
  const WeakActuatorMotion held = weak_actuators_under_saturation(config_, 6.0);
  AllocationConfig trim_hold_only = config_;
  trim_hold_only.surface_change_hold_weight = 0.0;
  const WeakActuatorMotion swinging = weak_actuators_under_saturation(trim_hold_only, 6.0);
  std::printf("surfaces' TV over 200 steps %.3g rad, %.3g without the change hold (largest deflection %.3g / %.3g rad)\n",
              held.surface_tv_rad, swinging.surface_tv_rad, held.surface_rad, swinging.surface_rad);
  EXPECT_LT(held.surface_tv_rad, 0.25 * swinging.surface_tv_rad);
  EXPECT_GT(swinging.surface_tv_rad, 1.0) << "the case does not swing the surfaces: it tests nothing";
}

// Wing-borne, after a locked elevator, the tilts carry part of the pitch trim; the moment
// demand's step-to-step noise (the rate loop's) is then the rotors' to follow, not the
// tilts': a tilt turns a propeller of a few newtons and makes little moment per radian.
// With the rotor-borne weight the tilts slew at their rate to hold the force too, and the
// rate window leaves the force unmet every other step; that shortfall must not release
// them (unmet_moment_change_weight_cap is for moments only: for any axis, 3.2 rad here).
struct WingBorneMotion {
  double tilt_tv_rad = 0.0, rotor_tv_n = 0.0, worst_error = 0.0;
};

WingBorneMotion wing_borne_motion_under_moment_noise(const AllocationConfig& config) {
  const vehicle::VehicleDescription& v = test_vehicle();
  ScriptedClock clock;
  const ReferenceOperatingPoint cruise = reference_operating_points(v)[2];
  const int elevator = v.actuator_index("elevator");
  FaultSet locked;
  locked.add({elevator, FaultKind::kLock, 0.1 * v.actuators[elevator].max});
  const Wrench trim = vehicle::EffectivenessModel(v).wrench(cruise.command, cruise.dynamic_pressure_pa);
  Allocator allocator(v, config, clock, SolverKind::kIpopt);
  ActuatorVector previous = cruise.command;
  WingBorneMotion motion;
  for (int step = 0; step < 400; ++step) {
    Wrench desired = trim;
    desired[4] += step % 2 ? 0.05 : -0.05;  // Nm of pitch, alternating
    const AllocationResult& r = allocator.allocate(request_at(cruise, previous, desired), locked);
    if (step >= 200) {  // the lock taken over
      for (int k = 0; k < kRotorCount; ++k) {
        motion.tilt_tv_rad += std::abs(r.command[v.tilt_index(k)] - previous[v.tilt_index(k)]);
        motion.rotor_tv_n += std::abs(r.command[v.thrust_index(k)] - previous[v.thrust_index(k)]);
      }
      const AllocationProblem& p = allocator.last_problem();
      motion.worst_error = std::max(motion.worst_error, normalised_error(p, r.status.achieved_wrench, desired));
    }
    previous = r.command;
  }
  return motion;
}

TEST_F(AllocatorTest, WingBorneTiltsLeaveAMomentDemandsStepNoiseToTheRotors) {
  const WingBorneMotion held = wing_borne_motion_under_moment_noise(config_);
  AllocationConfig light = config_;
  const int wing_borne = static_cast<int>(FlightPhase::kFixedWing);
  light.change_weight[wing_borne].tilt = light.change_weight[static_cast<int>(FlightPhase::kMultirotor)].tilt;
  const WingBorneMotion chasing = wing_borne_motion_under_moment_noise(light);
  std::printf("over 200 steps: tilts %.3g rad (%.3g with the rotor-borne weight), rotors %.3g N (%.3g), worst error %.2g (%.2g)\n",
              held.tilt_tv_rad, chasing.tilt_tv_rad, held.rotor_tv_n, chasing.rotor_tv_n, held.worst_error,
              chasing.worst_error);
  EXPECT_GT(chasing.tilt_tv_rad, 0.5) << "the noise does not move the tilts: the case tests nothing";
  EXPECT_LT(held.tilt_tv_rad, 0.05 * chasing.tilt_tv_rad);
  EXPECT_LT(held.worst_error, config_.saturation_tolerance) << "the rotors meet the demand instead";
}

TEST_F(AllocatorTest, OverBudgetSolveReturnsTheBestFeasiblePointAndIsCounted) {
  // Every clock read advances 1 ms against a 2 ms budget: Ipopt is stopped in its first
  // iterations and the best point it evaluated is used.
  AllocationConfig c = config_;
  c.solve_budget_us = 2000.0;
  ScriptedClock slow(1000000);
  Allocator allocator(v_, c, slow, SolverKind::kIpopt);
  const ReferenceOperatingPoint& hover = points_[0];
  Wrench desired;
  desired << 0.0, 0.0, -v_.weight_n(), 1.0, 1.0, 1.0;
  const AllocationRequest request = request_at(hover, hover.command, desired);
  const AllocationResult& r = allocator.allocate(request, {});
  EXPECT_EQ(r.status.outcome, SolveOutcome::kDeadline);
  EXPECT_EQ(r.status.deadline_misses, 1u);
  const AllocationProblem& p = allocator.last_problem();
  const ActuatorVector x = r.command.cwiseQuotient(p.range);
  EXPECT_TRUE((x.array() >= p.lo.array() - 1e-15).all() && (x.array() <= p.hi.array() + 1e-15).all());
  EXPECT_LE(p.objective(x), p.objective(p.clamp_to_window(p.x_previous)) + 1e-12) << "no worse than holding";
  allocator.allocate(request, {});
  EXPECT_EQ(allocator.allocate(request, {}).status.deadline_misses, 3u);
}

TEST_F(AllocatorTest, NonFiniteOrImpossibleInputIsRejectedCountedAndTheLastCommandHeld) {
  Allocator allocator(v_, config_, clock_, SolverKind::kIpopt);
  const ReferenceOperatingPoint& hover = points_[0];
  Wrench desired;
  desired << 0.0, 0.0, -v_.weight_n(), 0.0, 0.0, 0.0;
  const ActuatorVector good = allocator.allocate(request_at(hover, hover.command, desired), {}).command;
  AllocationRequest bad = request_at(hover, good, desired);
  bad.desired_wrench_body[4] = std::nan("");
  const AllocationResult& r = allocator.allocate(bad, {});
  EXPECT_EQ(r.status.outcome, SolveOutcome::kFailed);
  EXPECT_EQ(r.status.rejected_requests, 1u);
  EXPECT_EQ(r.command, good);
  EXPECT_STRNE(Allocator::request_problem(bad), "");
  AllocationRequest negative_q = request_at(hover, good, desired);
  negative_q.operating_point.dynamic_pressure_pa = -1.0;
  EXPECT_EQ(allocator.allocate(negative_q, {}).status.rejected_requests, 2u);
  FaultSet impossible;
  impossible.add({v_.actuator_count() + 3, FaultKind::kLoss, 0.0});
  EXPECT_EQ(allocator.allocate(request_at(hover, good, desired), impossible).status.rejected_requests, 3u);
}

}  // namespace
}  // namespace vtol::allocation
