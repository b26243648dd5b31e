// The DDS layer between real processes over real Cyclone DDS: publish/subscribe, deadline
// and liveliness after a writer is killed, transient-local history for a late joiner,
// 12 participants in 12 processes, and wrong type/topic errors.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <memory>
#include <thread>

#include "vtol/common/endpoint.hpp"
#include "vtol/common/lockstep.hpp"
#include "vtol/common/waitset.hpp"
#include "vtol/testing/child_process.hpp"

using namespace std::chrono_literals;
using vtol::testing::bin_path;
using vtol::testing::ChildProcess;
using Clock = std::chrono::steady_clock;

class Bus : public ::testing::Test {
 protected:
  void SetUp() override { vtol::testing::isolate_dds_domain(); }
};

TEST_F(Bus, PublishSubscribeAcrossTwoProcesses) {
  ChildProcess sub({bin_path("vtol-bus-peer"), "subscribe", "ActuatorCommand", "--count", "20", "--timeout", "20"});
  ASSERT_TRUE(sub.wait_for_line("ready", 10s));
  ChildProcess pub({bin_path("vtol-bus-peer"), "publish", "ActuatorCommand", "--count", "20", "--rate", "200",
                    "--wait-readers", "1"});
  std::vector<int> steps;
  while (auto line = sub.read_line(20s)) {
    if (line->rfind("step ", 0) == 0) steps.push_back(std::stoi(line->substr(5)));
    if (line->rfind("done", 0) == 0) break;
  }
  ASSERT_EQ(sub.wait(10s), 0);
  // keep-last 1 may drop intermediate samples for a slow reader but never reorders them,
  // and the last one always arrives (reliable).
  ASSERT_FALSE(steps.empty());
  EXPECT_EQ(steps.back(), 19);
  for (std::size_t i = 1; i < steps.size(); ++i) EXPECT_LT(steps[i - 1], steps[i]);
  EXPECT_EQ(pub.wait(10s), 0);
}

TEST_F(Bus, DeadlineMissedAndLivelinessLostAfterWriterIsKilled) {
  vtol::bus::Participant p;
  vtol::bus::Reader<vtol_msg_ActuatorCommand> reader(p, "ActuatorCommand");
  const double deadline_s = p.qos().profile(p.qos().topic("ActuatorCommand").profile).deadline_s;
  const double lease_s = p.qos().profile(p.qos().topic("ActuatorCommand").profile).liveliness_lease_s;
  ASSERT_GT(deadline_s, 0.0);
  ASSERT_GT(lease_s, 0.0);

  ChildProcess pub({bin_path("vtol-bus-peer"), "publish", "ActuatorCommand", "--count", "0", "--rate", "100",
                    "--wait-readers", "1"});
  ASSERT_TRUE(pub.wait_for_line("matched", 15s));
  // Samples flow faster than the deadline: no miss while the writer lives.
  int received = 0;
  const auto until = Clock::now() + 1s;
  while (Clock::now() < until) {
    received += reader.take_each([](const vtol_msg_ActuatorCommand&) {});
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_GT(received, 20);
  const auto before = reader.status();
  EXPECT_EQ(before.alive_writers, 1);

  pub.signal(SIGKILL);
  const auto killed_at = Clock::now();
  ASSERT_TRUE(pub.wait(5s));
  double deadline_seen_s = -1, liveliness_seen_s = -1;
  while (Clock::now() - killed_at < 3s && (deadline_seen_s < 0 || liveliness_seen_s < 0)) {
    const auto s = reader.status();
    const double t = std::chrono::duration<double>(Clock::now() - killed_at).count();
    if (deadline_seen_s < 0 && s.deadline_missed_total > before.deadline_missed_total) deadline_seen_s = t;
    if (liveliness_seen_s < 0 && s.alive_writers == 0) liveliness_seen_s = t;
    std::this_thread::sleep_for(2ms);
  }
  ASSERT_GE(deadline_seen_s, 0) << "deadline miss never reported";
  ASSERT_GE(liveliness_seen_s, 0) << "liveliness loss never reported";
  // Both arrive about one period after the last sample, and not before it is due.
  EXPECT_LT(deadline_seen_s, deadline_s + 0.2);
  EXPECT_GT(liveliness_seen_s, lease_s * 0.5);
  EXPECT_LT(liveliness_seen_s, lease_s + 0.5);
  std::printf("deadline missed after %.3f s (deadline %.3f), liveliness lost after %.3f s (lease %.3f)\n",
              deadline_seen_s, deadline_s, liveliness_seen_s, lease_s);
}

TEST_F(Bus, TransientLocalLateJoinerReceivesHistory) {
  ChildProcess pub({bin_path("vtol-bus-peer"), "publish", "FaultReport", "--count", "3", "--rate", "100", "--hold"});
  ASSERT_TRUE(pub.wait_for_line("published 3", 15s));
  // The reader exists only now: what it gets is history kept by the writer's durability service.
  vtol::bus::Participant p;
  vtol::bus::Reader<vtol_msg_FaultReport> reader(p, "FaultReport");
  std::vector<uint64_t> steps;
  const auto until = Clock::now() + 10s;
  while (steps.size() < 3 && Clock::now() < until) {
    reader.take_each([&](const vtol_msg_FaultReport& r) { steps.push_back(r.header.step); });
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(steps, (std::vector<uint64_t>{0, 1, 2}));
}

TEST_F(Bus, TwelveParticipantsInTwelveProcessesOnOneHost) {
  constexpr int kMembers = 12;
  std::vector<std::unique_ptr<ChildProcess>> members;
  for (int i = 0; i < kMembers; ++i) {
    members.push_back(std::make_unique<ChildProcess>(std::vector<std::string>{
        bin_path("vtol-bus-peer"), "member", "--id", "m" + std::to_string(i), "--expect", std::to_string(kMembers),
        "--timeout", "40"}));
  }
  for (int i = 0; i < kMembers; ++i) {
    const auto line = members[i]->wait_for_line("saw", 60s);
    ASSERT_TRUE(line) << "member " << i << " reported nothing";
    EXPECT_EQ(*line, "saw " + std::to_string(kMembers)) << "member " << i;
  }
}

TEST_F(Bus, TopicWithWrongTypeIsRejectedByName) {
  vtol::bus::Participant p;
  try {
    vtol::bus::Writer<vtol_msg_SimStep> w(p, "ActuatorCommand");
    FAIL() << "no error";
  } catch (const vtol::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("topics.ActuatorCommand.type"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'SimStep'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(vtol::bus::Reader<vtol_msg_SimStep>(p, "NoSuchTopic"), vtol::ConfigError);
}

TEST_F(Bus, WaitSetWakesOnDataAndOnWake) {
  vtol::bus::Participant p;
  vtol::bus::Writer<vtol_msg_SimStep> w(p, "SimStep");
  vtol::bus::Reader<vtol_msg_SimStep> r(p, "SimStep");
  vtol::bus::WaitSet ws(p);
  ws.attach(r);
  EXPECT_FALSE(ws.wait(0.05));  // nothing yet: times out
  vtol_msg_SimStep s{};
  s.header.step = 7;
  w.write(s);
  EXPECT_TRUE(ws.wait(2.0));
  vtol_msg_SimStep got{};
  EXPECT_TRUE(r.take_latest(got));
  EXPECT_EQ(got.header.step, 7u);
  std::thread waker([&] {
    std::this_thread::sleep_for(50ms);
    ws.wake();
  });
  const auto t0 = Clock::now();
  EXPECT_FALSE(ws.wait(5.0));
  EXPECT_LT(Clock::now() - t0, 2s);
  waker.join();
}

TEST_F(Bus, LockstepBarrierWaitsForEveryComponentOfTheStep) {
  vtol::bus::Participant p;
  vtol::bus::LockstepBarrier barrier(p, {"sensing", "controller"});
  vtol::bus::StepAcknowledger sensing(p, "sensing");
  vtol::bus::StepAcknowledger controller(p, "controller");
  ASSERT_TRUE(barrier.wait_discovered(5.0));
  sensing.ack(0);
  const auto missing = barrier.wait_all(0, 0.2);
  ASSERT_EQ(missing, std::vector<std::string>{"controller"});
  controller.ack(1);  // an ack for a later step does not complete step 0
  EXPECT_EQ(barrier.wait_all(0, 0.2), std::vector<std::string>{"controller"});
  controller.ack(0);
  EXPECT_TRUE(barrier.wait_all(0, 2.0).empty());
  sensing.ack(1);
  EXPECT_TRUE(barrier.wait_all(1, 2.0).empty());  // the early ack of step 1 was kept
}

TEST_F(Bus, LockstepBarrierWaitsForAComponentOnlyAtTheStepItNamedNextAndAtTheFinalStep) {
  vtol::bus::Participant p;
  vtol::bus::LockstepBarrier barrier(p, {"sensing"}, {"detector_roll"});
  vtol::bus::StepAcknowledger sensing(p, "sensing");
  vtol::bus::StepAcknowledger detector(p, "detector_roll");
  ASSERT_TRUE(barrier.wait_discovered(5.0));
  // Before its first ack a component is waited for at every step.
  sensing.ack(0);
  EXPECT_EQ(barrier.wait_all(0, 0.2), std::vector<std::string>{"detector_roll"});
  detector.ack(0, 5);  // its next frame to use is that of step 5
  EXPECT_TRUE(barrier.wait_all(0, 2.0).empty());
  for (uint64_t k = 1; k < 5; ++k) {
    sensing.ack(k);
    EXPECT_TRUE(barrier.wait_all(k, 2.0).empty()) << "step " << k << " waited for a component that consumes nothing of it";
  }
  sensing.ack(5);
  EXPECT_EQ(barrier.wait_all(5, 0.2), std::vector<std::string>{"detector_roll"});
  detector.ack(5, vtol::bus::kNextStepFinal);  // only the final step from now on
  EXPECT_TRUE(barrier.wait_all(5, 2.0).empty());
  sensing.ack(6);
  EXPECT_TRUE(barrier.wait_all(6, 2.0).empty());
  // The final step waits for everyone, whatever they said.
  sensing.ack(7);
  EXPECT_EQ(barrier.wait_all(7, 0.2, true), std::vector<std::string>{"detector_roll"});
  detector.ack(7);
  EXPECT_TRUE(barrier.wait_all(7, 2.0, true).empty());
}

TEST_F(Bus, LockstepBarrierDropsAnObserverWhoseWriterIsGoneAndOnlyThen) {
  vtol::bus::Participant p;
  vtol::bus::LockstepBarrier barrier(p, {"sensing"}, {"detector_roll"});
  vtol::bus::StepAcknowledger sensing(p, "sensing");
  auto detector = std::make_unique<vtol::bus::StepAcknowledger>(p, "detector_roll");
  ASSERT_TRUE(barrier.wait_discovered(5.0));
  EXPECT_EQ(barrier.expected(), (std::vector<std::string>{"sensing", "detector_roll"}));
  sensing.ack(0);
  // A live observer is waited for like any component.
  EXPECT_EQ(barrier.wait_all(0, 0.2), std::vector<std::string>{"detector_roll"});
  detector->ack(0);
  EXPECT_TRUE(barrier.wait_all(0, 2.0).empty());
  sensing.ack(1);
  detector.reset();  // its process ended: the StepAck writer is gone
  EXPECT_TRUE(barrier.wait_all(1, 2.0).empty()) << "a lost observer stalled the step";
  EXPECT_EQ(barrier.take_dropped(), std::vector<std::string>{"detector_roll"});
  EXPECT_EQ(barrier.expected(), std::vector<std::string>{"sensing"});
  // A component of the control path is never dropped.
  EXPECT_EQ(barrier.wait_all(2, 0.2), std::vector<std::string>{"sensing"});
}
