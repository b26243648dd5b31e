// Which held ActuatorCommand a reader pairs with sample k: the one the plant says it
// applied, else the newest held before that one, and without an account the newest up to
// k-1 (command_in_force.hpp).
#include <gtest/gtest.h>

#include <cstdint>
#include <iterator>
#include <map>

#include "vtol/common/command_in_force.hpp"

namespace vtol::bus {
namespace {

// StepInput's look-up over a map of steps.
struct HeldSteps {
  std::map<std::uint64_t, int> held;
  const int* newest_up_to(std::uint64_t step) const {
    auto it = held.upper_bound(step);
    return it == held.begin() ? nullptr : &std::prev(it)->second;
  }
};

TEST(CommandInForce, TheAppliedStepIsUsedWhereHeldEvenWithNewerOnes) {
  const HeldSteps h{{{7, 70}, {8, 80}, {9, 90}}};
  // Realtime: sample 10 was reached under command 8, not 9.
  ASSERT_NE(command_in_force(h, 8, 10), nullptr);
  EXPECT_EQ(*command_in_force(h, 8, 10), 80);
  // Lockstep: command k-1.
  EXPECT_EQ(*command_in_force(h, 9, 10), 90);
}

TEST(CommandInForce, AnAppliedStepNotHeldFallsBackToTheNewestBeforeIt) {
  const HeldSteps h{{{5, 50}, {9, 90}}};
  EXPECT_EQ(*command_in_force(h, 8, 10), 50);
  EXPECT_EQ(command_in_force(h, 4, 10), nullptr);
}

TEST(CommandInForce, WithoutAnAccountTheNewestUpToTheStepBefore) {
  const HeldSteps h{{{8, 80}, {9, 90}, {10, 100}}};
  EXPECT_EQ(*command_in_force(h, std::nullopt, 10), 90);
  EXPECT_EQ(command_in_force(h, std::nullopt, 0), nullptr);
  EXPECT_EQ(command_in_force(HeldSteps{}, std::nullopt, 10), nullptr);
}

}  // namespace
}  // namespace vtol::bus
