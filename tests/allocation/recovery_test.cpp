// The one-rotor-lost hover case of the vehicle reference: with a motor lost, the two
// remaining rotors on the other diagonal spin the same way, so only thrust vectoring can
// cancel their reaction torque. The allocator, fed its own commands as the operating point
// (perfect actuators), must settle at a level hover trim: the diagonal pair tilted in
// opposite directions by the angle the geometry gives, the third rotor near zero.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace vtol::allocation {
namespace {

using namespace testing;

struct Geometry {
  int opposite = -1;               // the rotor diagonally opposite the lost one
  std::array<int, 2> pair{-1, -1};  // the other diagonal
};

// Finds the diagonals of a quad layout; empty when the geometry is not one.
Geometry diagonals(const vehicle::VehicleDescription& v, int lost) {
  Geometry g;
  const Eigen::Vector2d p = v.rotors[lost].position_body_m.head<2>();
  int k = 0;
  for (int r = 0; r < kRotorCount; ++r) {
    if (r == lost) continue;
    if ((v.rotors[r].position_body_m.head<2>() + p).norm() < 1e-6) {
      g.opposite = r;
    } else if (k < 2) {
      g.pair[k++] = r;
    }
  }
  return g;
}

TEST(OneRotorLostHover, SettlesAtTheThrustVectoringTrimForEveryRotor) {
  const auto& v = test_vehicle();
  const AllocationConfig config = test_config();
  const ReferenceOperatingPoint hover = reference_operating_points(v)[0];
  Wrench desired;
  desired << 0.0, 0.0, -v.weight_n(), 0.0, 0.0, 0.0;
  for (SolverKind kind : {SolverKind::kIpopt, SolverKind::kIpoptNlp}) {
    for (int lost = 0; lost < kRotorCount; ++lost) {
      const Geometry g = diagonals(v, lost);
      const vehicle::RotorDescription& a = v.rotors[g.pair[0]];
      const vehicle::RotorDescription& b = v.rotors[g.pair[1]];
      if (g.opposite < 0 || a.spin != b.spin || std::abs(a.position_body_m.y() + b.position_body_m.y()) > 1e-6) {
        GTEST_SKIP() << "the vehicle geometry is not the reference's symmetric quad-X with diagonal spin pairs";
      }
      // Static trim of the symmetric pair at equal thrust T and tilts +t, -t: yaw balance
      // T (-y_a sin t + y_b sin t) + 2 s c T cos t = 0.
      const double expected_tilt = std::atan(2.0 * a.spin_sign() * a.drag_torque_coefficient_m /
                                             (a.position_body_m.y() - b.position_body_m.y()));
      if (-std::abs(expected_tilt) < a.tilt_min_rad || std::abs(expected_tilt) > a.tilt_max_rad) {
        GTEST_SKIP() << "the tilt range does not reach the trim tilt " << expected_tilt << " rad";
      }
      FaultSet faults;
      faults.add({v.thrust_index(lost), FaultKind::kLoss, 0.0});
      ScriptedClock clock;
      Allocator allocator(v, config, clock, kind);
      ActuatorVector previous = hover.command;
      AllocationResult r;
      for (int step = 0; step < 200; ++step) {
        r = allocator.allocate(request_at(hover, previous, desired), faults);
        previous = r.command;
      }
      const std::string where = std::string(solver_name(kind)) + ", lost " + v.rotors[lost].name;
      EXPECT_EQ(r.status.outcome, SolveOutcome::kOptimal) << where;
      // Level hover in the exact model, not just the linearisation.
      const AllocationProblem& p = allocator.last_problem();
      EXPECT_LT(normalised_error(p, p.exact_wrench(r.command), desired), 1e-4) << where;
      const double tilt_a = r.command[v.tilt_index(g.pair[0])], tilt_b = r.command[v.tilt_index(g.pair[1])];
      EXPECT_LT(tilt_a * tilt_b, 0.0) << where << ": the pair tilts opposite ways";
      EXPECT_NEAR(tilt_a, expected_tilt, 0.1 * std::abs(expected_tilt)) << where;
      EXPECT_NEAR(tilt_b, -expected_tilt, 0.1 * std::abs(expected_tilt)) << where;
      const double max_thrust = v.actuators[v.thrust_index(g.opposite)].max;
      EXPECT_LT(r.command[v.thrust_index(g.opposite)], 0.05 * max_thrust) << where << ": the third rotor carries little";
      const double pair_thrust = v.weight_n() / (2.0 * std::cos(expected_tilt));
      EXPECT_NEAR(r.command[v.thrust_index(g.pair[0])], pair_thrust, 0.05 * pair_thrust) << where;
      EXPECT_NEAR(r.command[v.thrust_index(g.pair[1])], pair_thrust, 0.05 * pair_thrust) << where;
    }
  }
}

}  // namespace
}  // namespace vtol::allocation
