// vtol-detector and vtol-alfa replay as real processes over real Cyclone DDS: a replayed ALFA
// flight through two detector processes (each hosting part of alfa.yaml's pairs, in
// lockstep) raises exactly the alarms of the offline evaluation; bad frames are rejected,
// counted and reported in ComponentStatus; SIGTERM and bad flags end the processes cleanly.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "vtol/alfa/evaluation.hpp"
#include "vtol/common/endpoint.hpp"
#include "vtol/common/lockstep.hpp"
#include "vtol/common/signal_frame_message.hpp"
#include "vtol/testing/child_process.hpp"

using namespace std::chrono_literals;
using vtol::testing::bin_path;
using vtol::testing::ChildProcess;
using Clock = std::chrono::steady_clock;

namespace {

const std::string kSource = VTOL_SOURCE_DIR;
const std::string kData = kSource + "/../shared/alfa";
const std::string kConfig = "config/detection/alfa.yaml";

class DetectorProcess : public ::testing::Test {
 protected:
  void SetUp() override { vtol::testing::isolate_dds_domain(); }
};

using AlarmKey = std::tuple<std::string, std::int64_t, bool>;  // pair, stamp, raised

std::string join(const std::vector<std::string>& names, std::size_t begin, std::size_t end) {
  std::string s;
  for (std::size_t i = begin; i < end; ++i) s += (s.empty() ? "" : ",") + names[i];
  return s;
}

// "frames N ..." summary line of a detector -> the number after `word`.
long field_of(const std::string& line, const std::string& word) {
  const std::size_t at = line.find(word + " ");
  return at == std::string::npos ? -1 : std::stol(line.substr(at + word.size() + 1));
}

TEST_F(DetectorProcess, ReplayThroughTwoDetectorProcessesRaisesTheOfflineAlarms) {
  if (!std::filesystem::exists(kData + "/manifest.csv")) {
    GTEST_SKIP() << "ALFA data not found at " << kData << " (the dataset is not in the repository)";
  }
  const vtol::alfa::EvalConfig config = vtol::alfa::load_eval_config(kSource + "/" + kConfig);
  std::vector<std::string> pairs;
  for (const auto& p : config.detector.bank.pairs) pairs.push_back(p.name);
  ASSERT_GE(pairs.size(), 2u);
  const std::size_t half = pairs.size() / 2;
  const std::string pairs_a = join(pairs, 0, half);
  const std::string pairs_b = join(pairs, half, pairs.size());

  std::map<std::string, vtol::alfa::ManifestEntry> manifest;
  for (const auto& e : vtol::alfa::read_manifest(kData + "/manifest.csv")) manifest[e.sequence] = e;
  // A rudder failure that is detected, a flight without failure, and an engine flight with an
  // alarm before its onset: alarms from both processes, and a flight that must stay silent.
  const std::vector<std::string> sequences = {"carbonZ_2018-09-11-15-06-34_2_rudder_right_failure",
                                              "carbonZ_2018-09-11-15-05-11_2_no_failure",
                                              "carbonZ_2018-07-30-16-39-00_2_engine_failure"};
  vtol::bus::Participant participant;
  vtol::bus::Reader<vtol_msg_Alarm> alarms(participant, "Alarm");
  std::size_t total_alarms = 0;
  for (const std::string& sequence : sequences) {
    SCOPED_TRACE(sequence);
    ASSERT_TRUE(manifest.count(sequence));
    const vtol::alfa::SequenceResult offline = vtol::alfa::evaluate_sequence(kData, manifest.at(sequence), config, 5.0, "");
    std::vector<AlarmKey> expected;
    for (const auto& a : offline.alarms) expected.emplace_back(a.pair, a.stamp_ns, a.raised);
    total_alarms += expected.size();

    ChildProcess a({bin_path("vtol-detector"), "--config", kConfig, "--pairs", pairs_a, "--lockstep-id", "det-a"});
    ChildProcess b({bin_path("vtol-detector"), "--config", kConfig, "--pairs", pairs_b, "--lockstep-id", "det-b"});
    ASSERT_TRUE(a.wait_for_line("ready", 10s));
    ASSERT_TRUE(b.wait_for_line("ready", 10s));
    // Our Alarm reader must know both writers before the first alarm can be written.
    const auto until = Clock::now() + 10s;
    while (alarms.status().matched_writers < 2 && Clock::now() < until) std::this_thread::sleep_for(5ms);
    ASSERT_GE(alarms.status().matched_writers, 2u);

    ChildProcess replay({bin_path("vtol-alfa"), "replay", "--data", kData, "--sequence", sequence, "--config", kConfig,
                         "--fast", "--lockstep", "det-a,det-b"});
    const auto done = replay.wait_for_line("replayed", 60s);
    ASSERT_TRUE(done);
    EXPECT_EQ(replay.wait(10s), 0);
    EXPECT_NE(done->find("replayed " + std::to_string(offline.frames) + " of " + std::to_string(offline.frames)),
              std::string::npos)
        << *done;
    for (ChildProcess* detector : {&a, &b}) {
      const auto summary = detector->wait_for_line("frames", 10s);
      ASSERT_TRUE(summary) << "detector did not stop on the final SimStep";
      EXPECT_EQ(field_of(*summary, "accepted"), offline.frames) << *summary;
      EXPECT_EQ(field_of(*summary, "rejected"), 0) << *summary;
      EXPECT_EQ(field_of(*summary, "missed"), 0) << *summary;
      EXPECT_EQ(detector->wait(5s), 0);
    }
    // Alarm is reliable keep-all: everything written has arrived once the writers are gone.
    std::vector<AlarmKey> received;
    alarms.take_each([&](const vtol_msg_Alarm& m) { received.emplace_back(m.pair, m.header.stamp_ns, m.raised); });
    // Order between the two processes is not defined; within the flight it is by stamp.
    std::sort(received.begin(), received.end(), [](const AlarmKey& x, const AlarmKey& y) {
      return std::tie(std::get<1>(x), std::get<0>(x)) < std::tie(std::get<1>(y), std::get<0>(y));
    });
    std::sort(expected.begin(), expected.end(), [](const AlarmKey& x, const AlarmKey& y) {
      return std::tie(std::get<1>(x), std::get<0>(x)) < std::tie(std::get<1>(y), std::get<0>(y));
    });
    EXPECT_EQ(received, expected);
    if (manifest.at(sequence).failed == "none") {
      EXPECT_TRUE(expected.empty()) << "alfa.yaml alarms on a healthy flight";
    }
  }
  EXPECT_GT(total_alarms, 0u) << "no alarm in any chosen flight: the comparison proves nothing";
}

// Writes frame k and waits for the detector's StepAck k, re-sending like the plant does
// (samples written before discovery completes may be lost).
void send_in_lockstep(vtol::bus::Writer<vtol_msg_SignalFrame>& w, vtol::bus::LockstepBarrier& barrier,
                      const vtol_msg_SignalFrame& m) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    w.write(m);
    if (barrier.wait_all(m.header.step, 0.5).empty()) return;
  }
  FAIL() << "no StepAck for step " << m.header.step;
}

// A vtol-detector process hosting alfa.yaml's sideforce pair and acknowledging as "det",
// with what feeds it in lockstep: the participant, the frame and step writers, the barrier.
struct SideforceDetector {
  vtol::bus::Participant participant;
  vtol::bus::Reader<vtol_msg_ComponentStatus> status{participant, "ComponentStatus"};
  vtol::bus::Reader<vtol_msg_PairResidual> residuals{participant, "PairResidual"};
  vtol::bus::Writer<vtol_msg_SignalFrame> frames{participant, "SignalFrame"};
  vtol::bus::Writer<vtol_msg_SimStep> steps{participant, "SimEnd"};  // the final step
  vtol::bus::LockstepBarrier barrier{participant, {"det"}};
  ChildProcess process{{bin_path("vtol-detector"), "--config", kConfig, "--pairs", "sideforce", "--lockstep-id", "det"}};
  vtol::SignalFrame frame;
  vtol_msg_SignalFrame message{};

  SideforceDetector() { frame.signals = {{"accel_y", 0, 0.1, true}, {"gyro_z", 0, 0.01, true}, {"gyro_x", 0, -0.02, true}}; }
  bool started() { return process.wait_for_line("ready", 10s).has_value() && barrier.wait_discovered(10.0); }
  void end_at(std::uint64_t step, std::int64_t stamp_ns) {
    vtol_msg_SimStep last{};
    vtol::bus::stamp(last, step, stamp_ns, "test");
    last.final_step = true;
    steps.write(last);
  }
};

TEST_F(DetectorProcess, BadFramesAreRejectedCountedAndReported) {
  SideforceDetector d;
  ASSERT_TRUE(d.started());
  auto& [participant, status, residuals, frames, steps, barrier, det, f, m] = d;
  const auto send = [&](std::uint64_t step, std::int64_t stamp_ns, auto&& edit) {
    f.stamp_ns = stamp_ns;
    vtol::to_message(f, step, "test", m);
    edit(m);
    send_in_lockstep(frames, barrier, m);
  };
  const auto none = [](vtol_msg_SignalFrame&) {};
  // Stamps 50 ms apart: alfa.yaml's 20 Hz, so no frame is skipped for coming too soon.
  send(0, 50'000'000, none);                                                        // accepted
  send(1, 100'000'000, [](vtol_msg_SignalFrame& x) { x.pairs[0].measured = NAN; });  // non-finite
  send(2, 50'000'000, none);                                                        // stamp not increasing
  send(3, 150'000'000, [](vtol_msg_SignalFrame& x) { x.count = vtol_msg_MAX_SIGNAL_PAIRS + 1; });  // malformed
  send(4, 200'000'000, [](vtol_msg_SignalFrame& x) {                                // accepted: NaN only in
    x.pairs[1].valid = false;                                                       // an invalid pair
    x.pairs[1].measured = NAN;
  });
  send_in_lockstep(frames, barrier, m);                                             // re-send of step 4
  d.end_at(4, 200'000'000);

  const auto summary = det.wait_for_line("frames", 10s);
  ASSERT_TRUE(summary) << "detector did not stop on the final SimStep";
  EXPECT_EQ(det.wait(5s), 0);
  EXPECT_EQ(field_of(*summary, "accepted"), 2) << *summary;
  EXPECT_EQ(field_of(*summary, "rejected"), 3) << *summary;
  EXPECT_EQ(field_of(*summary, "(malformed"), 1) << *summary;
  EXPECT_EQ(field_of(*summary, "non-finite"), 1) << *summary;
  EXPECT_EQ(field_of(*summary, "stamp"), 1) << *summary;
  EXPECT_GE(field_of(*summary, "repeated"), 1) << *summary;

  // The last status (transient-local, keyed by component) carries the count and the state.
  vtol_msg_ComponentStatus latest{};
  bool got = false;
  const auto until = Clock::now() + 5s;
  while (Clock::now() < until) {
    status.take_each([&](const vtol_msg_ComponentStatus& s) {
      if (std::strcmp(s.component, "det") == 0) {
        latest = s;
        got = true;
      }
    });
    if (got && latest.state == vtol_msg_COMPONENT_STOPPING) break;
    std::this_thread::sleep_for(10ms);
  }
  ASSERT_TRUE(got);
  EXPECT_EQ(latest.state, vtol_msg_COMPONENT_STOPPING);
  EXPECT_EQ(latest.rejected_samples, 3u);
  EXPECT_NE(std::string(latest.message).find("rejected 3"), std::string::npos) << latest.message;

  // One residual per pair per accepted frame (plus the re-sent one), none for rejected frames;
  // none carries a non-finite number.
  std::vector<std::uint64_t> residual_steps;
  residuals.take_each([&](const vtol_msg_PairResidual& r) {
    residual_steps.push_back(r.header.step);
    EXPECT_TRUE(std::isfinite(r.prediction) && std::isfinite(r.measured) && std::isfinite(r.error) &&
                std::isfinite(r.z_score));
    EXPECT_STREQ(r.pair, "sideforce");
  });
  ASSERT_GE(residual_steps.size(), 3u);
  for (std::uint64_t s : residual_steps) EXPECT_TRUE(s == 0 || s == 4) << "residual for rejected step " << s;
}

TEST_F(DetectorProcess, StopsOnSigtermAndRefusesBadFlags) {
  ChildProcess det({bin_path("vtol-detector"), "--config", kConfig});
  ASSERT_TRUE(det.wait_for_line("ready", 10s));
  const auto sent = Clock::now();
  det.signal(SIGTERM);
  EXPECT_EQ(det.wait(5s), 0);
  EXPECT_LT(Clock::now() - sent, 3s);

  ChildProcess unknown({bin_path("vtol-detector"), "--config", kConfig, "--pairs", "thrust,aileron_x"});
  EXPECT_EQ(unknown.wait(10s), 2);
  ChildProcess missing({bin_path("vtol-detector"), "--config", "config/detection/missing.yaml"});
  EXPECT_EQ(missing.wait(10s), 2);
  ChildProcess both({bin_path("vtol-alfa"), "replay", "--sequence", "x", "--config", kConfig, "--fast", "--speed", "2"});
  EXPECT_EQ(both.wait(10s), 2);
  ChildProcess no_sequence({bin_path("vtol-alfa"), "replay", "--config", kConfig});
  EXPECT_EQ(no_sequence.wait(10s), 2);
}

}  // namespace

TEST_F(DetectorProcess, FramesFasterThanTheConfiguredRateAreUsedAtItsRateAndWaitedForOnlyThere) {
  // The models are fitted per sample at the config's rate (alfa.yaml: 20 Hz); of frames at
  // 100 Hz (10 ms apart) one in five is stepped. Once the frames' clock is known (two equal
  // spacings, at step 2) the detector acknowledges only the frames it uses, each StepAck
  // naming the next, and the final step.
  SideforceDetector d;
  vtol::bus::Reader<vtol_msg_StepAck> acks(d.participant, "StepAck");
  ASSERT_TRUE(d.started());
  auto& [participant, status, residuals, frames, steps, barrier, det, f, m] = d;
  constexpr std::uint64_t kFrames = 20;
  for (std::uint64_t k = 0; k < kFrames; ++k) {
    f.stamp_ns = static_cast<std::int64_t>(k) * 10'000'000;
    vtol::to_message(f, k, "test", m);
    send_in_lockstep(frames, barrier, m);
  }
  d.end_at(kFrames - 1, static_cast<std::int64_t>(kFrames - 1) * 10'000'000);
  const auto summary = det.wait_for_line("frames", 10s);
  ASSERT_TRUE(summary) << "detector did not stop on the final SimStep";
  EXPECT_EQ(det.wait(5s), 0);
  EXPECT_EQ(field_of(*summary, "accepted"), 4) << *summary;  // stamps 0, 50, 100, 150 ms
  EXPECT_EQ(field_of(*summary, "decimated"), 16) << *summary;
  EXPECT_EQ(field_of(*summary, "rejected"), 0) << *summary;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> acked;  // step, next_step
  acks.take_each([&](const vtol_msg_StepAck& a) { acked.emplace_back(a.header.step, a.next_step); });
  const std::vector<std::pair<std::uint64_t, std::uint64_t>> expected{{0, 1}, {1, 2}, {2, 5}, {5, 10}, {10, 15}, {15, 20}, {19, 20}};
  EXPECT_EQ(acked, expected);
}
