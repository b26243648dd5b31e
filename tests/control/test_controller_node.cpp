// vtol-controller as a real process over DDS: each SensorData of step k yields
// WrenchSetpoint k and ControlSetpoint k, then StepAck k; a repeated step is answered
// again without stepping twice; a NaN sample is rejected, counted, and the last good output
// is held; with saturation feedback a lockstep step waits for the allocation of the step
// before it; bad flags and files exit 2.
#include <gtest/gtest.h>

#include <signal.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <thread>

#include "vtol/common/endpoint.hpp"
#include "vtol/testing/child_process.hpp"
#include "vtol/testing/eventually.hpp"

using namespace std::chrono_literals;
using vtol::testing::bin_path;
using vtol::testing::ChildProcess;
using vtol::testing::eventually;
using Clock = std::chrono::steady_clock;

namespace {

std::string write_mission() {
  const std::string path = ::testing::TempDir() + "/controller_node_mission_" + std::to_string(getpid()) + ".yaml";
  std::ofstream f(path);
  f << "mission:\n  acceptance_radius_m: 0.5\n  cruise_acceptance_radius_m: 20\n  waypoints:\n"
       "    - {action: takeoff, position_ned_m: [0, 0, -10]}\n"
       "    - {action: hover, position_ned_m: [0, 0, -10], hold_s: 5}\n"
       "    - {action: land, position_ned_m: [0, 0, 0]}\n";
  return path;
}

// Level, at rest, 10 m up: what the controller sees in a steady hover.
vtol_msg_SensorData hover_sample(uint64_t step) {
  vtol_msg_SensorData s{};
  s.header.step = step;
  s.header.stamp_ns = static_cast<int64_t>(step) * 4000000;
  s.accel_body_mps2[2] = -9.80665;
  s.attitude_q_wxyz[0] = 1.0;
  s.gnss_valid = true;
  s.position_ned_m[2] = -10.0;
  return s;
}

class ControllerNode : public ::testing::Test {
 protected:
  void SetUp() override { vtol::testing::isolate_dds_domain(); }
};

}  // namespace

TEST_F(ControllerNode, AnswersEachStepOnceWithWrenchSetpointAndAck) {
  vtol::bus::Participant p;
  vtol::bus::Writer<vtol_msg_SensorData> sensors(p, "SensorData");
  vtol::bus::Reader<vtol_msg_WrenchSetpoint> wrench(p, "WrenchSetpoint");
  vtol::bus::Reader<vtol_msg_StepAck> acks(p, "StepAck");
  vtol::bus::Reader<vtol_msg_ComponentStatus> status(p, "ComponentStatus");
  ChildProcess node({bin_path("vtol-controller"), "--mission", write_mission()});
  ASSERT_TRUE(node.wait_for_line("ready", 20s));
  // The node's StepAck writer is made once it hears the SensorData writer: a sample written
  // before it has matched ours from its side would be lost to its volatile reader.
  ASSERT_TRUE(eventually(
      [&] { return sensors.matched_readers() > 0 && wrench.status().matched_writers > 0 && acks.status().matched_writers > 0; }, 10s))
      << "the node never heard the test's writers";

  auto answer_of = [&](uint64_t step, vtol_msg_WrenchSetpoint& out) {
    bool got_wrench = false, got_ack = false;
    const auto deadline = Clock::now() + 5s;
    while (!(got_wrench && got_ack) && Clock::now() < deadline) {
      wrench.take_each([&](const vtol_msg_WrenchSetpoint& w) {
        if (w.header.step == step) {
          out = w;
          got_wrench = true;
        }
      });
      acks.take_each([&](const vtol_msg_StepAck& a) { got_ack = got_ack || (a.header.step == step && !strcmp(a.component, "controller")); });
      std::this_thread::sleep_for(1ms);
    }
    return got_wrench && got_ack;
  };

  const double weight_n = 5.0 * 9.80665;
  vtol_msg_WrenchSetpoint w{};
  for (uint64_t k = 0; k < 50; ++k) {
    sensors.write(hover_sample(k));
    ASSERT_TRUE(answer_of(k, w)) << "no answer for step " << k;
  }
  // Airborne at the take-off altitude: a multirotor phase whose thrust carries the weight.
  EXPECT_EQ(w.phase, vtol_msg_PHASE_MULTIROTOR);
  EXPECT_NEAR(-w.force_body_n[2], weight_n, 0.05 * weight_n);

  // Repeated step: the same answer again.
  vtol_msg_WrenchSetpoint again{};
  sensors.write(hover_sample(49));
  ASSERT_TRUE(answer_of(49, again));
  EXPECT_EQ(again.force_body_n[2], w.force_body_n[2]);

  // NaN sample: rejected, last good output held (no NaN reaches the allocator).
  auto bad = hover_sample(50);
  bad.gyro_body_radps[1] = std::nan("");
  sensors.write(bad);
  vtol_msg_WrenchSetpoint held{};
  ASSERT_TRUE(answer_of(50, held));
  for (double f : held.force_body_n) EXPECT_TRUE(std::isfinite(f));
  for (double m : held.moment_body_nm) EXPECT_TRUE(std::isfinite(m));
  EXPECT_EQ(held.force_body_n[2], w.force_body_n[2]);

  node.signal(SIGTERM);
  EXPECT_EQ(node.wait(10s), 0);
  uint64_t rejected = 0;
  status.take_each([&](const vtol_msg_ComponentStatus& s) { rejected = std::max<uint64_t>(rejected, s.rejected_samples); });
  EXPECT_EQ(rejected, 1u);
}

TEST_F(ControllerNode, WithAllocationFeedbackALockstepStepWaitsForTheAllocationBeforeIt) {
  vtol::bus::Participant p;
  vtol::bus::Writer<vtol_msg_SensorData> sensors(p, "SensorData");
  vtol::bus::Writer<vtol_msg_AllocationStatus> allocation(p, "AllocationStatus");
  vtol::bus::Reader<vtol_msg_WrenchSetpoint> wrench(p, "WrenchSetpoint");
  vtol::bus::Reader<vtol_msg_StepAck> acks(p, "StepAck");
  ChildProcess node({bin_path("vtol-controller"), "--mission", write_mission(), "--allocation-feedback"});
  ASSERT_TRUE(node.wait_for_line("ready", 20s));
  // As above: the StepAck writer says the node hears both of the test's writers.
  ASSERT_TRUE(eventually(
      [&] {
        return sensors.matched_readers() > 0 && allocation.matched_readers() > 0 && wrench.status().matched_writers > 0 &&
               acks.status().matched_writers > 0;
      },
      10s))
      << "the node never heard the test's writers";
  auto answered = [&](uint64_t step, std::chrono::milliseconds within) {
    bool got = false;
    const auto deadline = Clock::now() + within;
    while (!got && Clock::now() < deadline) {
      wrench.take_each([&](const vtol_msg_WrenchSetpoint& w) { got = got || w.header.step == step; });
      std::this_thread::sleep_for(1ms);
    }
    return got;
  };
  auto status_of = [](uint64_t step, double unallocated_roll_nm) {
    vtol_msg_AllocationStatus a{};
    a.header.step = step;
    a.desired_wrench[3] = unallocated_roll_nm;
    return a;
  };

  // The first step needs no feedback.
  sensors.write(hover_sample(0));
  ASSERT_TRUE(answered(0, 5s));
  // Step 1 waits for the allocation of step 0, however long it takes.
  sensors.write(hover_sample(1));
  EXPECT_FALSE(answered(1, 500ms)) << "stepped without the allocation of the step before";
  allocation.write(status_of(0, 0.5));
  EXPECT_TRUE(answered(1, 5s));
  // A status with a non-finite moment still releases the next step (the last good feedback is kept).
  allocation.write(status_of(1, std::nan("")));
  sensors.write(hover_sample(2));
  EXPECT_TRUE(answered(2, 5s));
  // A status that arrives first lets the step run at once.
  allocation.write(status_of(2, 0.0));
  std::this_thread::sleep_for(50ms);
  sensors.write(hover_sample(3));
  EXPECT_TRUE(answered(3, 5s));
  // Step 4 waits for the allocation of step 3, which never comes (paced on the wall clock,
  // the allocator missed it): the next sample, step 5, goes ahead without waiting.
  sensors.write(hover_sample(4));
  EXPECT_FALSE(answered(4, 300ms));
  sensors.write(hover_sample(5));
  EXPECT_TRUE(answered(5, 5s)) << "a skipped step must not stall the controller";

  node.signal(SIGTERM);
  EXPECT_EQ(node.wait(10s), 0);
}

TEST_F(ControllerNode, BadMissionOrFlagExitsTwo) {
  ChildProcess missing({bin_path("vtol-controller"), "--mission", "/nonexistent/mission.yaml"});
  EXPECT_EQ(missing.wait(10s), 2);
  ChildProcess no_flag({bin_path("vtol-controller")});
  EXPECT_EQ(no_flag.wait(10s), 2);
  const std::string bad = ::testing::TempDir() + "/bad_mission.yaml";
  std::ofstream(bad) << "mission:\n  waypoints:\n    - {action: fly, position_ned_m: [0, 0, -10]}\n";
  ChildProcess bad_action({bin_path("vtol-controller"), "--mission", bad});
  EXPECT_EQ(bad_action.wait(10s), 2);
}
