// What a restarted allocator takes over (allocator_state.hpp): what is written reads back
// exactly, and a file that is not such a record is a ConfigError naming the field.
#include <gtest/gtest.h>

#include <string>

#include "test_support.hpp"
#include "vtol/allocation/allocator_state.hpp"
#include "vtol/testing/config_text.hpp"

namespace vtol::allocation {
namespace {

using testing::test_vehicle;

AllocatorState a_state() {
  AllocatorState s;
  s.time_s = 15.063999999999998;
  for (int i = 0; i < kActuatorCount; ++i) s.command[i] = 0.1 * i - 1.0 / 3.0;
  s.command[5] = 1.7129284737292769e-07;
  s.faults.add({test_vehicle().actuator_index("rotor_front_right"), FaultKind::kLoss, 0.0});
  s.faults.add({test_vehicle().actuator_index("elevator"), FaultKind::kLock, 0.10471975511965977});
  return s;
}

AllocatorState read_back(const std::string& yaml) {
  return parse_allocator_state(ConfigNode::parse(yaml, "allocator_state.yaml"), test_vehicle());
}

std::string error_of(const std::string& yaml) {
  return vtol::testing::config_error_of([&] { read_back(yaml); });
}

TEST(AllocatorState, WhatIsWrittenReadsBackExactly) {
  const AllocatorState s = a_state();
  const AllocatorState r = read_back(to_yaml(s, test_vehicle()));
  EXPECT_EQ(r.time_s, s.time_s);
  EXPECT_EQ(r.command, s.command);
  EXPECT_EQ(r.faults, s.faults);
  AllocatorState healthy = s;
  healthy.faults = FaultSet();
  EXPECT_EQ(read_back(to_yaml(healthy, test_vehicle())).faults.count, 0);
}

TEST(AllocatorState, ABadFileIsAConfigErrorNamingTheField) {
  const std::string good = to_yaml(a_state(), test_vehicle());
  auto with = [&](const std::string& from, const std::string& to) { return vtol::testing::with_replaced(good, from, to); };
  EXPECT_NE(error_of(with("command: [", "command: [1, ")).find("command"), std::string::npos);
  EXPECT_NE(error_of(with("time_s: 15", "time_s: -15")).find("time_s"), std::string::npos);
  EXPECT_NE(error_of(with("command: [-0.33333333333333331", "command: [.nan")).find("command[0]"), std::string::npos);
  EXPECT_NE(error_of(with("rotor_front_right", "rotor_middle")).find("faults[0].actuator"), std::string::npos);
  EXPECT_NE(error_of(with("kind: lock", "kind: stuck")).find("faults[1].kind"), std::string::npos);
  EXPECT_NE(error_of(with("kind: loss, value: 0", "kind: loss, value: 3")).find("faults[0]"), std::string::npos);
  EXPECT_NE(error_of(good + "warm_start: []\n").find("warm_start"), std::string::npos);
}

}  // namespace
}  // namespace vtol::allocation
