// vtol-identifier as a real process over DDS, in lockstep: per step k the test writes
// SensorData k and ActuatorCommand k (hover, full rotor and tilt feedback) and waits for the
// node's StepAck k. While the feedback follows the commands no FaultReport is written; when
// the front-right rotor's thrust estimate collapses, one FaultReport names it (LOSS, value
// 0) within the persistence time, acknowledged in the same step; a detector's Alarm heard
// after it corroborates it (a second report with the detector_alarm evidence bit, from the
// step after the Alarm's frame); rotors spinning up from idle at the start are no loss; a
// bad config exits 2.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>

#include "vtol/common/endpoint.hpp"
#include "vtol/common/fault_evidence.hpp"
#include "vtol/testing/child_process.hpp"
#include "vtol/testing/eventually.hpp"
#include "vtol/vehicle/vehicle_description.hpp"

using namespace std::chrono_literals;
using vtol::testing::bin_path;
using vtol::testing::ChildProcess;
using Clock = std::chrono::steady_clock;

namespace {

class IdentifierNode : public ::testing::Test {
 protected:
  void SetUp() override {
    vtol::testing::isolate_dds_domain();
    vehicle_ = vtol::vehicle::load_vehicle(vtol::vehicle::kDefaultVehicleFile);
  }

  void open(vtol::bus::Participant& p) {
    sensors_ = std::make_unique<vtol::bus::Writer<vtol_msg_SensorData>>(p, "SensorData");
    commands_ = std::make_unique<vtol::bus::Writer<vtol_msg_ActuatorCommand>>(p, "ActuatorCommand");
    reports_ = std::make_unique<vtol::bus::Reader<vtol_msg_FaultReport>>(p, "FaultReport");
    acks_ = std::make_unique<vtol::bus::Reader<vtol_msg_StepAck>>(p, "StepAck");
    alarms_ = std::make_unique<vtol::bus::Writer<vtol_msg_Alarm>>(p, "Alarm");
  }

  // Discovery: every endpoint of the test matched with the node's.
  void wait_matched() {
    vtol::testing::eventually(
        [&] {
          return sensors_->matched_readers() > 0 && commands_->matched_readers() > 0 && reports_->status().matched_writers > 0 &&
                 acks_->status().matched_writers > 0 && alarms_->matched_readers() > 0;
        },
        10s);
  }

  // Step k: level hover; rotor 0's thrust estimate is `rotor0_feedback_n`, the others'
  // `others_feedback_n` (default: the hover thrust). True when the node acknowledged k;
  // reports written meanwhile are appended to `reports`.
  bool step(uint64_t k, double rotor0_feedback_n, std::vector<vtol_msg_FaultReport>& reports, double others_feedback_n = -1.0) {
    const double hover_n = vehicle_.weight_n() / 4.0;
    if (others_feedback_n < 0.0) others_feedback_n = hover_n;
    vtol_msg_SensorData s{};
    s.header.step = k;
    s.header.stamp_ns = static_cast<int64_t>(k) * 4000000;
    s.accel_body_mps2[2] = -vehicle_.gravity_mps2;
    s.attitude_q_wxyz[0] = 1.0;
    s.gnss_valid = true;
    s.actuator_count = vehicle_.actuator_count();
    for (int i = 0; i < 8; ++i) {
      s.actuator_feedback_valid[i] = true;
      s.actuator_feedback[i] = i < 4 ? others_feedback_n : 0.0;
    }
    s.actuator_feedback[0] = rotor0_feedback_n;
    vtol_msg_ActuatorCommand c{};
    c.header.step = k;
    c.header.stamp_ns = s.header.stamp_ns;
    c.count = vehicle_.actuator_count();
    for (int r = 0; r < 4; ++r) c.command[r] = hover_n;
    sensors_->write(s);
    commands_->write(c);
    bool acked = false;
    const auto deadline = Clock::now() + 10s;
    while (!acked && Clock::now() < deadline) {
      reports_->take_each([&](const vtol_msg_FaultReport& r) { reports.push_back(r); });
      acks_->take_each([&](const vtol_msg_StepAck& a) {
        if (a.header.step == k && std::string(a.component) == "identifier") acked = true;
      });
      if (!acked) std::this_thread::sleep_for(200us);
    }
    reports_->take_each([&](const vtol_msg_FaultReport& r) { reports.push_back(r); });
    return acked;
  }

  vtol::vehicle::VehicleDescription vehicle_;
  std::unique_ptr<vtol::bus::Writer<vtol_msg_SensorData>> sensors_;
  std::unique_ptr<vtol::bus::Writer<vtol_msg_ActuatorCommand>> commands_;
  std::unique_ptr<vtol::bus::Reader<vtol_msg_FaultReport>> reports_;
  std::unique_ptr<vtol::bus::Reader<vtol_msg_StepAck>> acks_;
  std::unique_ptr<vtol::bus::Writer<vtol_msg_Alarm>> alarms_;
};

}  // namespace

TEST_F(IdentifierNode, LostRotorFeedbackBecomesOneFaultReport) {
  vtol::bus::Participant p;
  open(p);
  ChildProcess node({bin_path("vtol-identifier")});
  ASSERT_TRUE(node.wait_for_line("ready", 20s));
  wait_matched();
  std::vector<vtol_msg_FaultReport> reports;
  const double hover_n = vehicle_.weight_n() / 4.0;
  uint64_t k = 0;
  for (; k < 100; ++k) ASSERT_TRUE(step(k, hover_n, reports)) << "no StepAck for step " << k;
  EXPECT_TRUE(reports.empty()) << "a report while every actuator follows its command";

  // Rotor 0 stops: its thrust estimate reads nothing from step 100 on.
  const uint64_t onset = k;
  uint64_t reported_step = 0;
  for (; k < onset + 25; ++k) {
    ASSERT_TRUE(step(k, 0.0, reports)) << "no StepAck for step " << k;
    if (!reports.empty() && reported_step == 0) reported_step = k;
  }
  ASSERT_EQ(reports.size(), 1u);
  const vtol_msg_FaultReport& r = reports.front();
  EXPECT_EQ(r.report_id, 1u);
  EXPECT_EQ(std::string(r.header.source), "identifier");
  ASSERT_EQ(r.count, 1);
  EXPECT_EQ(r.faults[0].actuator, vehicle_.actuator_index("rotor_front_right"));
  EXPECT_EQ(r.faults[0].kind, vtol_msg_FAULT_LOSS);
  EXPECT_DOUBLE_EQ(r.faults[0].value, 0.0);
  // The persistence time is 5 steps: the report is of the 5th step without thrust, and it
  // arrived before that step's acknowledgement.
  EXPECT_EQ(r.header.step, onset + 4);
  EXPECT_EQ(reported_step, onset + 4);
  EXPECT_EQ(r.faults[0].detected_stamp_ns, static_cast<int64_t>(onset + 4) * 4000000);
  EXPECT_EQ(r.faults[0].evidence, vtol::kEvidenceFeedback);

  // The roll-rate detector alarms with frame onset + 6 (its statistic over threshold from
  // onset + 5), written after step onset + 24 and given time to arrive (in a run the
  // detector writes it before acknowledging its frame, long before the next step): the
  // next step computed reports the fault again, corroborated.
  vtol_msg_Alarm a{};
  a.header.step = onset + 6;
  a.header.stamp_ns = static_cast<int64_t>(onset + 6) * 4000000;
  std::snprintf(a.pair, sizeof a.pair, "roll_rate");
  a.raised = true;
  a.onset_stamp_ns = static_cast<int64_t>(onset + 5) * 4000000;
  alarms_->write(a);
  std::this_thread::sleep_for(100ms);
  for (; k < onset + 40; ++k) ASSERT_TRUE(step(k, 0.0, reports)) << "no StepAck for step " << k;
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_EQ(reports[1].report_id, 2u);
  EXPECT_EQ(reports[1].header.step, onset + 25) << "the first step computed after the Alarm arrived";
  ASSERT_EQ(reports[1].count, 1);
  EXPECT_EQ(reports[1].faults[0].actuator, r.faults[0].actuator);
  EXPECT_EQ(reports[1].faults[0].evidence, vtol::kEvidenceFeedback | vtol::kEvidenceDetectorAlarm);
  node.signal(SIGTERM);
  EXPECT_EQ(node.wait(10s), 0);
}

TEST_F(IdentifierNode, RotorsSpinningUpFromIdleAtTheStartAreNoLoss) {
  // Step 0's feedback says idle (a ground start) while the first command asks for hover:
  // the node takes the rotors at their measured thrust and expects the spin-up, so a
  // healthy spin-up through the motors' own lag is not a loss.
  vtol::bus::Participant p;
  open(p);
  ChildProcess node({bin_path("vtol-identifier")});
  ASSERT_TRUE(node.wait_for_line("ready", 20s));
  wait_matched();
  // The motors' first-order speed lag (vehicle file) from idle to the hover thrust.
  const vtol::vehicle::RotorDescription& rotor = vehicle_.rotors[0];
  const double k_t = rotor.thrust_coefficient_n_per_radps2, idle_n = 0.3, hover_n = vehicle_.weight_n() / 4.0;
  const double decay = std::exp(-0.004 / rotor.time_constant_up_s), target = std::sqrt(hover_n / k_t);
  double speed = std::sqrt(idle_n / k_t);
  std::vector<vtol_msg_FaultReport> reports;
  for (uint64_t k = 0; k < 50; ++k) {
    const double thrust_n = k_t * speed * speed;
    ASSERT_TRUE(step(k, thrust_n, reports, thrust_n)) << "no StepAck for step " << k;
    speed = target + (speed - target) * decay;
  }
  EXPECT_TRUE(reports.empty()) << "a report for a healthy spin-up";
  node.signal(SIGTERM);
  EXPECT_EQ(node.wait(10s), 0);
}

TEST_F(IdentifierNode, BadConfigExitsTwo) {
  ChildProcess missing({bin_path("vtol-identifier"), "--config", "/nonexistent/identification.yaml"});
  EXPECT_EQ(missing.wait(10s), 2);
}
