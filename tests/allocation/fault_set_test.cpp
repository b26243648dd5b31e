// Fault sets: what a node must reject (with a reason it can log) and what a valid set does
// to the problem.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace vtol::allocation {
namespace {

using testing::test_vehicle;

FaultSet one(int actuator, FaultKind kind, double value) {
  FaultSet f;
  f.add({actuator, kind, value});
  return f;
}

void expect_rejected(const FaultSet& f, const std::string& words) {
  const FaultValidation v = validate_fault_set(test_vehicle(), f);
  EXPECT_FALSE(v.valid);
  EXPECT_NE(v.reason.find(words), std::string::npos) << "reason: " << v.reason;
}

TEST(FaultSet, AcceptsEveryPlausibleSingleFailure) {
  const auto& v = test_vehicle();
  for (const auto& point : reference_operating_points(v)) {
    for (const FaultCase& c : single_failure_cases(v, point)) {
      const FaultValidation r = validate_fault_set(v, c.faults);
      EXPECT_TRUE(r.valid) << c.name << ": " << r.reason;
    }
  }
  FaultSet several;
  several.add({v.thrust_index(0), FaultKind::kLoss, 0.0});
  several.add({v.actuator_index("elevator"), FaultKind::kLock, 0.1});
  several.add({v.thrust_index(2), FaultKind::kLoss, 0.5});
  several.add({v.actuator_index("rudder"), FaultKind::kNone, 0.0});
  EXPECT_TRUE(validate_fault_set(v, several).valid);
}

TEST(FaultSet, RejectsUnknownActuatorsAndImpossibleValuesWithAReason) {
  const auto& v = test_vehicle();
  expect_rejected(one(-1, FaultKind::kLoss, 0.0), "unknown actuator -1");
  expect_rejected(one(v.actuator_count(), FaultKind::kLoss, 0.0), "unknown actuator");
  expect_rejected(one(v.thrust_index(1), FaultKind::kLoss, 1.5), "outside [0, 1]");
  expect_rejected(one(v.thrust_index(1), FaultKind::kLoss, -0.1), "outside [0, 1]");
  expect_rejected(one(v.thrust_index(1), FaultKind::kLoss, std::nan("")), "not finite");
  expect_rejected(one(v.thrust_index(1), FaultKind::kLock, 0.0), "cannot lock");
  expect_rejected(one(v.tilt_index(1), FaultKind::kLoss, 0.5), "cannot lose efficiency");
  const int elevator = v.actuator_index("elevator");
  expect_rejected(one(elevator, FaultKind::kLock, v.actuators[elevator].max + 0.1), "outside the actuator range");
  FaultSet twice = one(elevator, FaultKind::kLock, 0.1);
  twice.add({elevator, FaultKind::kLock, 0.2});
  expect_rejected(twice, "more than one fault");
  FaultSet too_many;
  too_many.count = kMaxFaults + 1;
  expect_rejected(too_many, "fault count");
  // The reason names the actuator, so a log line can be acted on.
  const FaultValidation r = validate_fault_set(v, one(elevator, FaultKind::kLock, 2.0));
  EXPECT_EQ(r.entry, 0);
  EXPECT_NE(r.reason.find("elevator"), std::string::npos);
}

TEST(FaultSet, ALostMotorTakesItsTiltAndParksIt) {
  const auto& v = test_vehicle();
  const int rotor = 1;
  const FaultEffect e = fault_effect(v, one(v.thrust_index(rotor), FaultKind::kLoss, 0.0), 0.0, 0.0);
  EXPECT_EQ(e.removed_mask, (1u << v.thrust_index(rotor)) | (1u << v.tilt_index(rotor)));
  EXPECT_EQ(e.efficiency.rotor[rotor], 0.0);
  EXPECT_EQ(e.park_command[v.tilt_index(rotor)], 0.0);
  EXPECT_EQ(e.fixed_value[v.thrust_index(rotor)], 0.0);
}

TEST(FaultSet, PartialLossScalesWithoutRemovingAndLockKeepsTheStuckValue) {
  const auto& v = test_vehicle();
  const FaultEffect partial = fault_effect(v, one(v.thrust_index(2), FaultKind::kLoss, 0.4), 0.0, 0.0);
  EXPECT_EQ(partial.removed_mask, 0u);
  EXPECT_DOUBLE_EQ(partial.efficiency.rotor[2], 0.4);
  const int aileron = v.actuator_index("aileron_left");
  const FaultEffect lock = fault_effect(v, one(aileron, FaultKind::kLock, -0.2), 0.0, 0.0);
  EXPECT_EQ(lock.removed_mask, 1u << aileron);
  EXPECT_DOUBLE_EQ(lock.fixed_value[aileron], -0.2);
  EXPECT_DOUBLE_EQ(lock.efficiency.surface[0], 1.0) << "a locked surface still produces its wrench";
}

}  // namespace
}  // namespace vtol::allocation
