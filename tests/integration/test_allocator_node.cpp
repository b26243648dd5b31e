// vtol-allocator as a real process over DDS: each step's WrenchSetpoint and SensorData
// yield an ActuatorCommand of that step; a FaultReport stamped k is applied from step k+1 (the
// lost motor is no longer commanded and its tilt is parked); a report naming an unknown
// actuator is rejected and changes nothing.
#include <gtest/gtest.h>
#include <signal.h>

#include <cstring>
#include <memory>
#include <thread>

#include "vtol/common/endpoint.hpp"
#include "vtol/testing/child_process.hpp"
#include "vtol/testing/eventually.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

using namespace std::chrono_literals;
using vtol::testing::bin_path;
using vtol::testing::ChildProcess;
using Clock = std::chrono::steady_clock;

namespace {

class AllocatorNode : public ::testing::Test {
 protected:
  void SetUp() override {
    vtol::testing::isolate_dds_domain();
    vehicle_ = vtol::vehicle::load_vehicle(vtol::vehicle::kDefaultVehicleFile);
  }

  // Sends step k's inputs (level hover wrench) and returns the command answered for k.
  bool step(uint64_t k, vtol_msg_ActuatorCommand& cmd, vtol_msg_AllocationStatus& status) {
    vtol_msg_SensorData s{};
    s.header.step = k;
    s.header.stamp_ns = static_cast<int64_t>(k) * 4000000;
    s.attitude_q_wxyz[0] = 1.0;
    s.gnss_valid = true;
    vtol_msg_WrenchSetpoint w{};
    w.header.step = k;
    w.header.stamp_ns = s.header.stamp_ns;
    w.phase = vtol_msg_PHASE_MULTIROTOR;
    w.force_body_n[2] = -vehicle_.weight_n();
    sensors_->write(s);
    wrench_->write(w);
    bool got_cmd = false, got_status = false;
    const auto deadline = Clock::now() + 10s;
    while (!(got_cmd && got_status) && Clock::now() < deadline) {
      commands_->take_each([&](const vtol_msg_ActuatorCommand& c) {
        if (c.header.step == k) {
          cmd = c;
          got_cmd = true;
        }
      });
      statuses_->take_each([&](const vtol_msg_AllocationStatus& a) {
        if (a.header.step == k) {
          status = a;
          got_status = true;
        }
      });
      std::this_thread::sleep_for(500us);
    }
    return got_cmd && got_status;
  }

  void open(vtol::bus::Participant& p) {
    sensors_ = std::make_unique<vtol::bus::Writer<vtol_msg_SensorData>>(p, "SensorData");
    wrench_ = std::make_unique<vtol::bus::Writer<vtol_msg_WrenchSetpoint>>(p, "WrenchSetpoint");
    faults_ = std::make_unique<vtol::bus::Writer<vtol_msg_FaultReport>>(p, "FaultReport");
    commands_ = std::make_unique<vtol::bus::Reader<vtol_msg_ActuatorCommand>>(p, "ActuatorCommand");
    statuses_ = std::make_unique<vtol::bus::Reader<vtol_msg_AllocationStatus>>(p, "AllocationStatus");
  }

  vtol::vehicle::VehicleDescription vehicle_;
  std::unique_ptr<vtol::bus::Writer<vtol_msg_SensorData>> sensors_;
  std::unique_ptr<vtol::bus::Writer<vtol_msg_WrenchSetpoint>> wrench_;
  std::unique_ptr<vtol::bus::Writer<vtol_msg_FaultReport>> faults_;
  std::unique_ptr<vtol::bus::Reader<vtol_msg_ActuatorCommand>> commands_;
  std::unique_ptr<vtol::bus::Reader<vtol_msg_AllocationStatus>> statuses_;
};

}  // namespace

TEST_F(AllocatorNode, HoverWrenchThenFaultReportAppliedOnTheNextStep) {
  vtol::bus::Participant p;
  open(p);
  ChildProcess node({bin_path("vtol-allocator")});
  ASSERT_TRUE(node.wait_for_line("ready", 20s));
  // The node's StepAck writer is made once it hears the test's writers: a sample written
  // before they matched from its side would be lost to its volatile readers.
  vtol::bus::Reader<vtol_msg_StepAck> acks(p, "StepAck");
  ASSERT_TRUE(vtol::testing::eventually(
      [&] {
        return wrench_->matched_readers() > 0 && sensors_->matched_readers() > 0 && commands_->status().matched_writers > 0 &&
               acks.status().matched_writers > 0;
      },
      10s))
      << "the node never heard the test's writers";
  vtol_msg_ActuatorCommand cmd{};
  vtol_msg_AllocationStatus status{};
  uint64_t k = 0;
  // Rate limits let the command move only so far per step: run until it settles.
  for (; k < 200; ++k) ASSERT_TRUE(step(k, cmd, status)) << "no answer for step " << k;
  ASSERT_EQ(cmd.count, vehicle_.actuator_count());
  double thrust_sum = 0;
  for (int r = 0; r < vehicle_.rotor_count(); ++r) thrust_sum += cmd.command[vehicle_.thrust_index(r)];
  EXPECT_NEAR(thrust_sum, vehicle_.weight_n(), 0.01 * vehicle_.weight_n());
  EXPECT_EQ(status.failed_mask, 0u);

  // An impossible report (unknown actuator) is rejected: nothing changes.
  vtol_msg_FaultReport bad{};
  bad.header.step = k - 1;  // sent after step k-1: applies from k
  std::snprintf(bad.header.source, sizeof bad.header.source, "test");
  bad.report_id = 1;
  bad.count = 1;
  bad.faults[0].actuator = 42;
  bad.faults[0].kind = vtol_msg_FAULT_LOSS;
  faults_->write(bad);
  std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(step(k++, cmd, status));
  EXPECT_EQ(status.failed_mask, 0u);

  // Front-right motor lost, reported at step k: from step k+1 on it is removed and never
  // commanded. Step k is solved as if no report had come, whenever the report arrives.
  const int lost = vehicle_.actuator_index("rotor_front_right");
  ASSERT_GE(lost, 0);
  vtol_msg_FaultReport report{};
  report.header.step = k;
  std::snprintf(report.header.source, sizeof report.header.source, "test");
  report.report_id = 2;
  report.count = 1;
  report.faults[0].actuator = lost;
  report.faults[0].kind = vtol_msg_FAULT_LOSS;
  report.faults[0].value = 0.0;
  faults_->write(report);
  std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(step(k++, cmd, status));
  EXPECT_EQ(status.failed_mask, 0u) << "a report stamped k applied to step k";
  ASSERT_TRUE(step(k++, cmd, status));
  EXPECT_NE(status.failed_mask & (1u << lost), 0u);
  EXPECT_EQ(cmd.command[lost], 0.0);
  node.signal(SIGTERM);
  EXPECT_EQ(node.wait(10s), 0);
}

TEST_F(AllocatorNode, BadConfigOrSolverExitsTwo) {
  ChildProcess missing({bin_path("vtol-allocator"), "--config", "/nonexistent/allocation.yaml"});
  EXPECT_EQ(missing.wait(10s), 2);
  ChildProcess solver({bin_path("vtol-allocator"), "--solver", "magic"});
  EXPECT_EQ(solver.wait(10s), 2);
}
