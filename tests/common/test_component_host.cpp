// The component host over real Cyclone DDS in one process: a test component whose step k
// needs SensorData k (trigger) and WrenchSetpoint k (join), optionally AllocationStatus k-1;
// the test plays plant and upstream with real writers and reads the StepAcks and
// ComponentStatus the host writes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <thread>
#include <vector>

#include "vtol/common/component_host.hpp"
#include "vtol/testing/child_process.hpp"

namespace {

using namespace std::chrono_literals;
namespace bus = vtol::bus;

constexpr int64_t kStepPeriod_ns = 100'000'000;  // 0.1 s of simulation time per step

class Recorder final : public bus::StepComponent {
 public:
  explicit Recorder(bus::ComponentHost& host) : host_(host) {}
  void step(const bus::StepContext& ctx) override { computed.push_back(ctx.step); }
  void resend(const bus::StepContext& ctx) override { resent.push_back(ctx.step); }
  // Consumes the steps that are multiples of `every` (a detector at a fifth of the rate).
  uint64_t next_consumed_step(const bus::StepContext& ctx) const override { return (ctx.step / every + 1) * every; }
  uint64_t every = 1;
  bus::ComponentHealth health() const override {
    bus::ComponentHealth h;
    h.rejected_samples = rejected;
    h.degraded = rejected > 0;
    h.message = std::to_string(computed.size()) + " steps";
    return h;
  }
  std::vector<uint64_t> computed;
  std::vector<uint64_t> resent;
  uint64_t rejected = 0;

 private:
  bus::ComponentHost& host_;
};

template <typename T>
T sample_of(uint64_t step) {
  T s{};
  s.header.step = step;
  s.header.stamp_ns = static_cast<int64_t>(step) * kStepPeriod_ns;
  return s;
}

class ComponentHost : public ::testing::Test {
 protected:
  void SetUp() override { vtol::testing::isolate_dds_domain(); }

  // Builds the host: SensorData triggers, WrenchSetpoint k is joined (always awaited); with
  // previous_join AllocationStatus k-1 is joined with `previous_await`. Samples whose
  // header.source is "bad" are refused and counted by the component.
  void make(bool lockstep, bool previous_join = false, bus::Await previous_await = bus::Await::kAlways,
            bool acked_by_command = false) {
    bus::HostOptions o;
    o.id = "host-under-test";
    o.lockstep = lockstep;
    o.acked_by_command = acked_by_command;
    o.final_grace_s = 0.3;
    host = std::make_unique<bus::ComponentHost>(participant, o);
    component = std::make_unique<Recorder>(*host);
    Recorder* c = component.get();
    host->trigger<vtol_msg_SensorData>("SensorData", [c](const vtol_msg_SensorData& s) {
      if (std::string(s.header.source) != "bad") return true;
      ++c->rejected;
      return false;
    });
    auto& wrench = host->input<vtol_msg_WrenchSetpoint>("WrenchSetpoint");
    host->join(wrench, 0, bus::Await::kAlways);
    if (previous_join) {
      auto& status = host->input<vtol_msg_AllocationStatus>("AllocationStatus");
      host->join(status, -1, previous_await);
    }
  }

  // Spins the host until `done` holds or the timeout passes.
  bool spin_until(const std::function<bool()>& done, std::chrono::milliseconds timeout = 2000ms) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      host->spin_once(*component);
      if (done()) return true;
      std::this_thread::sleep_for(2ms);
    }
    return false;
  }
  // Spins for a while, for checks that something does not happen.
  void spin_for(std::chrono::milliseconds d) { spin_until([] { return false; }, d); }
  bool acked(uint64_t step) {
    bool got = false;
    acks.take_each([&](const vtol_msg_StepAck& a) { acked_steps.push_back(a.header.step); });
    for (uint64_t s : acked_steps) got = got || s == step;
    return got;
  }
  size_t computed_count() const { return component->computed.size(); }
  // Step k's joined WrenchSetpoint, then its SensorData trigger (the plant's usual order).
  void offer_step(uint64_t step) {
    wrenches.write(sample_of<vtol_msg_WrenchSetpoint>(step));
    sensors.write(sample_of<vtol_msg_SensorData>(step));
  }

  // Before the participant, which takes its domain from the environment: tests run side by
  // side (ctest -j) must not hear each other's samples.
  const int domain_ = vtol::testing::isolate_dds_domain();
  bus::Participant participant;
  bus::Writer<vtol_msg_SensorData> sensors{participant, "SensorData"};
  bus::Writer<vtol_msg_WrenchSetpoint> wrenches{participant, "WrenchSetpoint"};
  bus::Writer<vtol_msg_AllocationStatus> statuses{participant, "AllocationStatus"};
  bus::Writer<vtol_msg_SimStep> sim_steps{participant, "SimEnd"};  // the final step
  bus::Reader<vtol_msg_StepAck> acks{participant, "StepAck"};
  bus::Reader<vtol_msg_ComponentStatus> component_status{participant, "ComponentStatus"};
  std::vector<uint64_t> acked_steps;
  std::unique_ptr<bus::ComponentHost> host;
  std::unique_ptr<Recorder> component;
};

TEST_F(ComponentHost, AStepIsComputedOnceItsInputsAreInWhateverTheirOrder) {
  make(true);
  ASSERT_TRUE(spin_until([&] { return host->counters().steps == 0 && wrenches.matched_readers() > 0; }));
  // Trigger first, then its partner.
  sensors.write(sample_of<vtol_msg_SensorData>(0));
  spin_for(100ms);
  EXPECT_EQ(computed_count(), 0u) << "computed without the joined input";
  wrenches.write(sample_of<vtol_msg_WrenchSetpoint>(0));
  ASSERT_TRUE(spin_until([&] { return computed_count() == 1; }));
  EXPECT_TRUE(spin_until([&] { return acked(0); }));
  // Partner first, then the trigger.
  wrenches.write(sample_of<vtol_msg_WrenchSetpoint>(1));
  spin_for(50ms);
  EXPECT_EQ(computed_count(), 1u);
  sensors.write(sample_of<vtol_msg_SensorData>(1));
  ASSERT_TRUE(spin_until([&] { return computed_count() == 2; }));
  EXPECT_EQ(component->computed, (std::vector<uint64_t>{0, 1}));
  EXPECT_TRUE(spin_until([&] { return acked(1); }));
}

TEST_F(ComponentHost, ARepeatedStepIsAnsweredAgainNotComputedTwice) {
  make(true);
  offer_step(0);
  ASSERT_TRUE(spin_until([&] { return computed_count() == 1 && acked(0); }));
  acked_steps.clear();
  sensors.write(sample_of<vtol_msg_SensorData>(0));  // the plant re-sends step 0
  ASSERT_TRUE(spin_until([&] { return component->resent.size() == 1; }));
  EXPECT_EQ(component->resent.front(), 0u);
  EXPECT_EQ(computed_count(), 1u);
  EXPECT_EQ(host->counters().repeated, 1u);
  EXPECT_TRUE(spin_until([&] { return acked(0); })) << "a repeated step is acknowledged again";
  // An older step arriving late is neither computed nor answered.
  offer_step(5);
  ASSERT_TRUE(spin_until([&] { return computed_count() == 2; }));
  sensors.write(sample_of<vtol_msg_SensorData>(3));
  spin_for(100ms);
  EXPECT_EQ(component->computed, (std::vector<uint64_t>{0, 5}));
  EXPECT_EQ(component->resent.size(), 1u);
}

TEST_F(ComponentHost, AStepMissingAnInputWaitsUntilANewerStepOvertakesIt) {
  make(false);
  sensors.write(sample_of<vtol_msg_SensorData>(0));
  spin_for(100ms);
  EXPECT_EQ(computed_count(), 0u);
  // Its partner never comes; the next step is complete: step 0 is skipped, not waited for.
  offer_step(1);
  ASSERT_TRUE(spin_until([&] { return computed_count() == 1; }));
  EXPECT_EQ(component->computed.front(), 1u);
  EXPECT_EQ(host->counters().skipped, 1u);
}

TEST_F(ComponentHost, APreviousStepJoinIsAwaitedExceptAtTheFirstStepAndAfterAGap) {
  make(true, true);
  offer_step(0);
  ASSERT_TRUE(spin_until([&] { return computed_count() == 1; })) << "the first step has no k-1 to wait for";
  offer_step(1);
  spin_for(150ms);
  EXPECT_EQ(computed_count(), 1u) << "step 1 computed before the AllocationStatus of step 0";
  statuses.write(sample_of<vtol_msg_AllocationStatus>(0));
  ASSERT_TRUE(spin_until([&] { return computed_count() == 2; }));
  // Step 3 after a gap (step 2 never came): nothing of step 2 is awaited.
  offer_step(3);
  ASSERT_TRUE(spin_until([&] { return computed_count() == 3; }));
  EXPECT_EQ(component->computed, (std::vector<uint64_t>{0, 1, 3}));
}

// The partner was killed between its outputs of step 0: the plant had what it waits for and
// moved on, but the AllocationStatus of step 0 never comes, and the partner's replacement
// computes step 1 only after this component does. Once the replacement's writer has joined,
// step 1 goes on without it; step 2 awaits the new writer's step 1 again.
TEST_F(ComponentHost, APreviousStepJoinIsNotAwaitedOnceAReplacementWriterHasJoined) {
  make(true, true);
  offer_step(0);
  ASSERT_TRUE(spin_until([&] { return computed_count() == 1; }));
  offer_step(1);
  spin_for(150ms);
  ASSERT_EQ(computed_count(), 1u) << "the k-1 join is awaited while its writer is the same";
  bus::Participant restarted;
  bus::Writer<vtol_msg_AllocationStatus> replacement{restarted, "AllocationStatus"};
  ASSERT_TRUE(spin_until([&] { return computed_count() == 2; })) << "still waiting for the dead writer's sample";
  EXPECT_EQ(host->counters().waived, 1u);
  offer_step(2);
  spin_for(150ms);
  EXPECT_EQ(computed_count(), 2u) << "the replacement's sample of step 1 is awaited";
  replacement.write(sample_of<vtol_msg_AllocationStatus>(1));
  ASSERT_TRUE(spin_until([&] { return computed_count() == 3; }));
  EXPECT_EQ(host->counters().waived, 1u);
}

TEST_F(ComponentHost, ALockstepOnlyJoinIsNotAwaitedInRealtime) {
  make(false, true, bus::Await::kLockstepOnly);
  for (uint64_t k = 0; k < 3; ++k) {
    offer_step(k);
    ASSERT_TRUE(spin_until([&] { return computed_count() == k + 1; })) << "step " << k << " waited in realtime";
  }
  EXPECT_TRUE(acked_steps.empty() && !acked(0)) << "realtime mode acknowledges nothing";
}

TEST_F(ComponentHost, TheFinalStepAnnouncedBeforeItsInputsEndsTheRunOnlyOnceAnswered) {
  make(true);
  vtol_msg_SimStep final_step = sample_of<vtol_msg_SimStep>(2);
  final_step.final_step = true;
  sim_steps.write(final_step);
  for (uint64_t k = 0; k < 2; ++k) {
    offer_step(k);
    ASSERT_TRUE(spin_until([&] { return computed_count() == k + 1; }));
  }
  EXPECT_FALSE(host->finished()) << "stopped before the final step's inputs arrived";
  offer_step(2);
  ASSERT_TRUE(spin_until([&] { return computed_count() == 3; }));
  EXPECT_TRUE(host->finished());
}

TEST_F(ComponentHost, AFinalStepWhoseInputsNeverComeEndsTheRunAfterTheGrace) {
  make(true);
  vtol_msg_SimStep final_step = sample_of<vtol_msg_SimStep>(9);
  final_step.final_step = true;
  sim_steps.write(final_step);
  spin_for(100ms);
  EXPECT_FALSE(host->finished());
  EXPECT_TRUE(spin_until([&] { return host->finished(); }, 2000ms)) << "an upstream that died must not keep it running";
}

// Feeds steps first..last (trigger and join), each computed before the next is written.
#define VTOL_FEED(first, last)                                                                    \
  for (uint64_t k = (first); k <= (last); ++k) {                                                  \
    wrenches.write(sample_of<vtol_msg_WrenchSetpoint>(k));                                        \
    sensors.write(sample_of<vtol_msg_SensorData>(k));                                             \
    ASSERT_TRUE(spin_until([&] { return !component->computed.empty() && component->computed.back() == k; })) << "step " << k; \
  }

TEST_F(ComponentHost, OnlyTheStepsAComponentConsumesAndTheFinalStepAreAcknowledged) {
  make(true);
  component->every = 5;
  ASSERT_TRUE(spin_until([&] { return wrenches.matched_readers() > 0 && sensors.matched_readers() > 0; }));
  VTOL_FEED(0, 12);
  spin_for(100ms);
  acked(0);
  EXPECT_EQ(acked_steps, (std::vector<uint64_t>{0, 5, 10})) << "every step computed, only the consumed ones acknowledged";
  EXPECT_EQ(computed_count(), 13u);
  // The final step is acknowledged wherever it falls, here announced after it was computed.
  vtol_msg_SimStep final_step = sample_of<vtol_msg_SimStep>(12);
  final_step.final_step = true;
  sim_steps.write(final_step);
  EXPECT_TRUE(spin_until([&] { return acked(12); })) << "the final step, between two consumed ones, not acknowledged";
  EXPECT_TRUE(host->finished());
}

TEST_F(ComponentHost, AComponentAcknowledgedByTheCommandAcknowledgesItsFirstAndTheFinalStepOnly) {
  make(true, false, bus::Await::kAlways, true);
  ASSERT_TRUE(spin_until([&] { return wrenches.matched_readers() > 0 && sensors.matched_readers() > 0; }));
  // The final step announced first: acknowledged as it is computed.
  vtol_msg_SimStep final_step = sample_of<vtol_msg_SimStep>(6);
  final_step.final_step = true;
  sim_steps.write(final_step);
  VTOL_FEED(0, 6);
  spin_for(100ms);
  acked(0);
  EXPECT_EQ(acked_steps, (std::vector<uint64_t>{0, 6}));
  EXPECT_TRUE(host->finished());
}
#undef VTOL_FEED

TEST_F(ComponentHost, RefusedSamplesAreCountedInComponentStatusOnSimulationTime) {
  make(true);
  vtol_msg_SensorData bad = sample_of<vtol_msg_SensorData>(0);
  std::snprintf(bad.header.source, sizeof bad.header.source, "bad");
  wrenches.write(sample_of<vtol_msg_WrenchSetpoint>(0));
  sensors.write(bad);
  spin_for(100ms);
  EXPECT_EQ(computed_count(), 0u) << "a refused sample was stepped";
  // 25 steps of 0.1 s: statuses at 0, 1 and 2 s of simulation time, however fast they run.
  // (The topic keeps the newest status only: taken after every step.)
  std::vector<vtol_msg_ComponentStatus> got;
  for (uint64_t k = 1; k <= 25; ++k) {
    offer_step(k);
    ASSERT_TRUE(spin_until([&] { return computed_count() == k; }));
    spin_for(5ms);
    component_status.take_each([&](const vtol_msg_ComponentStatus& s) { got.push_back(s); });
  }
  ASSERT_EQ(got.size(), 3u);
  for (const auto& s : got) {
    EXPECT_STREQ(s.component, "host-under-test");
    EXPECT_EQ(s.rejected_samples, 1u);
    EXPECT_EQ(s.state, vtol_msg_COMPONENT_DEGRADED);
  }
  EXPECT_EQ(got[0].header.step, 1u);
  EXPECT_EQ(got[1].header.step, 11u);
  EXPECT_EQ(got[2].header.step, 21u);
}

// The gate on a host's trigger: a waitset wakes for a sample of a step from the threshold
// on, or of the step answered last (a re-send), not for the steps between; those are still
// there to take with the next one (SignalFrame keeps 64: a detector's trigger).
TEST(StepGate, WakesOnlyForAStepFromItsThresholdOrTheOneAnsweredLast) {
  vtol::testing::isolate_dds_domain();
  bus::Participant p;
  bus::Writer<vtol_msg_SignalFrame> w(p, "SignalFrame");
  bus::Reader<vtol_msg_SignalFrame> r(p, "SignalFrame");
  bus::StepGate<vtol_msg_SignalFrame> gate;
  ASSERT_TRUE(gate.available());
  bus::WaitSet ws(p);
  ws.attach(r, gate.filter());
  gate.open(5, 2);
  std::vector<uint64_t> taken;
  const auto take = [&] { r.take_each([&](const vtol_msg_SignalFrame& s) { taken.push_back(s.header.step); }); };
  w.write(sample_of<vtol_msg_SignalFrame>(3));
  w.write(sample_of<vtol_msg_SignalFrame>(4));
  EXPECT_FALSE(ws.wait(0.2)) << "woken for a step before the threshold";
  w.write(sample_of<vtol_msg_SignalFrame>(2));
  EXPECT_TRUE(ws.wait(2.0)) << "not woken for the step answered last";
  take();
  w.write(sample_of<vtol_msg_SignalFrame>(6));
  EXPECT_TRUE(ws.wait(2.0));
  take();
  EXPECT_EQ(taken, (std::vector<uint64_t>{3, 4, 2, 6})) << "the samples it slept through are taken, in order";
  gate.open(0, 0);  // everything wakes it again
  w.write(sample_of<vtol_msg_SignalFrame>(1));
  EXPECT_TRUE(ws.wait(2.0));
}

// The step trace (VTOL_STEP_TRACE) of a hosted component: for every computed step, when its
// trigger was written (the sample's source timestamp), the wake-up, begin, end and ack, in
// that order on one clock, in DIR/<id>.csv; nothing written when the variable is unset.
TEST_F(ComponentHost, ATracedHostRecordsEachStepsWriteWakeBeginEndAndAckInOrder) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("vtol_step_trace_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ::setenv("VTOL_STEP_TRACE", dir.c_str(), 1);
  make(true);
  ::unsetenv("VTOL_STEP_TRACE");
  for (uint64_t k = 0; k < 3; ++k) {
    offer_step(k);
    ASSERT_TRUE(spin_until([&] { return computed_count() == k + 1; }));
  }
  host.reset();  // the trace is written when the host ends
  std::ifstream csv(dir / "host-under-test.csv");
  ASSERT_TRUE(csv.good()) << "no trace file written";
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "step,event,t_ns");
  std::map<uint64_t, std::vector<std::pair<std::string, long long>>> events;
  while (std::getline(csv, line)) {
    std::istringstream fields(line);
    std::string step, event, t_ns;
    std::getline(fields, step, ',');
    std::getline(fields, event, ',');
    std::getline(fields, t_ns);
    events[std::stoull(step)].push_back({event, std::stoll(t_ns)});
  }
  ASSERT_EQ(events.size(), 3u);
  for (const auto& [step, list] : events) {
    ASSERT_EQ(list.size(), 5u) << "step " << step;
    const char* order[] = {"written", "wake", "begin", "end", "acked"};
    for (std::size_t i = 0; i < list.size(); ++i) {
      EXPECT_EQ(list[i].first, order[i]) << "step " << step;
      EXPECT_GT(list[i].second, 0) << "step " << step << " " << list[i].first;
      if (i > 0) {
        EXPECT_LE(list[i - 1].second, list[i].second) << "step " << step << " " << list[i].first << " before " << order[i - 1];
      }
    }
  }
  // Untraced (the variable unset when the host was made): no file.
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  make(true);
  host.reset();
  EXPECT_FALSE(std::filesystem::exists(dir / "host-under-test.csv"));
  std::filesystem::remove_all(dir);
}

}  // namespace
