// The detector node's edge, without a bus: SignalFrame topic <-> core frame conversion and its
// checks, the thinning of a fast source, pair subsets for one-process-per-pair hosting, and the flag list parser.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "vtol/detection/detection_config.hpp"
#include "vtol/detection/detector_processes.hpp"
#include "vtol/detection/frame_decimator.hpp"
#include "vtol/detection/name_list.hpp"
#include "vtol/common/signal_frame_message.hpp"

namespace vtol::detection {
namespace {

SignalFrame two_signal_frame() {
  SignalFrame f;
  f.stamp_ns = 1'536'693'598'533'612'056LL;
  f.signals = {{"roll", 12.5, 11.75, true}, {"accel_x", 0.0, -0.3125, false}};
  return f;
}

TEST(SignalFrameMessage, RoundTripKeepsEveryNumberBitForBit) {
  vtol_msg_SignalFrame m;
  to_message(two_signal_frame(), 42, "alfa-replay", m);
  EXPECT_EQ(m.header.step, 42u);
  EXPECT_EQ(m.header.stamp_ns, 1'536'693'598'533'612'056LL);
  EXPECT_STREQ(m.header.source, "alfa-replay");
  ASSERT_EQ(m.count, 2);
  SignalFrame back;
  ASSERT_EQ(from_message(m, back), FrameCheck::ok);
  const SignalFrame want = two_signal_frame();
  EXPECT_EQ(back.stamp_ns, want.stamp_ns);
  ASSERT_EQ(back.signals.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back.signals[i].name, want.signals[i].name);
    EXPECT_EQ(back.signals[i].commanded, want.signals[i].commanded);
    EXPECT_EQ(back.signals[i].measured, want.signals[i].measured);
    EXPECT_EQ(back.signals[i].valid, want.signals[i].valid);
  }
}

TEST(SignalFrameMessage, RejectsWhatTheCoreMustNotSee) {
  vtol_msg_SignalFrame m;
  to_message(two_signal_frame(), 0, "t", m);
  SignalFrame out;
  m.count = vtol_msg_MAX_SIGNAL_PAIRS + 1;
  EXPECT_EQ(from_message(m, out), FrameCheck::bad_count);
  m.count = -1;
  EXPECT_EQ(from_message(m, out), FrameCheck::bad_count);
  m.count = 2;
  m.pairs[0].measured = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(from_message(m, out), FrameCheck::non_finite);
  m.pairs[0].measured = 1.0;
  m.pairs[0].commanded = std::numeric_limits<double>::infinity();
  EXPECT_EQ(from_message(m, out), FrameCheck::non_finite);
  m.pairs[0].commanded = 1.0;
  std::memset(m.pairs[1].name, 'x', sizeof m.pairs[1].name);  // no terminating NUL
  EXPECT_EQ(from_message(m, out), FrameCheck::bad_name);
}

TEST(SignalFrameMessage, NumbersOfAnInvalidPairAreNotJudged) {
  vtol_msg_SignalFrame m;
  to_message(two_signal_frame(), 0, "t", m);
  m.pairs[1].measured = std::numeric_limits<double>::quiet_NaN();  // pair 1 is marked invalid
  SignalFrame out;
  EXPECT_EQ(from_message(m, out), FrameCheck::ok);
  EXPECT_FALSE(out.signals[1].valid);
}

TEST(SignalFrameMessage, RefusesFramesTheTopicCannotCarry) {
  vtol_msg_SignalFrame m;
  SignalFrame f;
  f.signals.resize(vtol_msg_MAX_SIGNAL_PAIRS + 1);
  for (std::size_t i = 0; i < f.signals.size(); ++i) f.signals[i].name = "s" + std::to_string(i);
  EXPECT_THROW(to_message(f, 0, "t", m), std::invalid_argument);
  f.signals.assign(1, {std::string(24, 'n'), 0.0, 0.0, true});  // string<23>
  EXPECT_THROW(to_message(f, 0, "t", m), std::invalid_argument);
  f.signals.assign(1, {std::string(23, 'n'), 0.0, 0.0, true});
  EXPECT_NO_THROW(to_message(f, 0, "t", m));
}

const char* kTwoPairs = R"(
frame_rate_hz: 20
defaults: {na: 1, bias: true, forgetting: 0.99, threshold: 3, window_s: 0.5, stabilisation_s: 2}
pairs:
  - {name: roll,  output: roll.measured,  inputs: [{signal: roll.commanded,  nb: 2}]}
  - {name: pitch, output: pitch.measured, inputs: [{signal: pitch.commanded, nb: 2}]}
)";

TEST(PairSubset, KeepsConfigOrderAndNamesUnknownPairs) {
  const DetectorBankConfig all = load_detector_setup(ConfigNode::parse(kTwoPairs)).bank;
  const DetectorBankConfig chosen = select_pairs(all, {"pitch", "roll"});
  ASSERT_EQ(chosen.pairs.size(), 2u);
  EXPECT_EQ(chosen.pairs[0].name, "roll");
  try {
    select_pairs(all, {"yaw"});
    FAIL() << "unknown pair accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown pair 'yaw' (configured: roll, pitch)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(select_pairs(all, {"roll", "roll"}), std::invalid_argument);
}

// The processes: block: which pairs each vtol-detector process of a deployment hosts.
TEST(DetectorProcesses, EveryPairInExactlyOneProcessElseTheFieldIsNamed) {
  const DetectorBankConfig bank = load_detector_setup(ConfigNode::parse(kTwoPairs)).bank;
  const auto one = load_detector_processes(ConfigNode::parse("{}"), bank);
  ASSERT_EQ(one.size(), 1u);  // no block: the whole bank in one process
  EXPECT_EQ(one[0].id, "detector");
  EXPECT_EQ(one[0].pairs, (std::vector<std::string>{"roll", "pitch"}));
  const auto two = load_detector_processes(
      ConfigNode::parse("processes: [{id: det_roll, pairs: [roll]}, {id: det_pitch, pairs: [pitch]}]"), bank);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1].id, "det_pitch");
  EXPECT_EQ(two[1].pairs, std::vector<std::string>{"pitch"});
  const auto rejects = [&](const char* text, const char* words) {
    try {
      load_detector_processes(ConfigNode::parse(text, "d.yaml"), bank);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("d.yaml"), std::string::npos) << e.what();
    }
  };
  rejects("processes: [{id: a, pairs: [roll]}]", "pair 'pitch' is hosted by no process");
  rejects("processes: [{id: a, pairs: [roll, pitch]}, {id: b, pairs: [roll]}]", "hosted twice");
  rejects("processes: [{id: a, pairs: [roll]}, {id: a, pairs: [pitch]}]", "names two processes");
  rejects("processes: [{id: a, pairs: [yaw, roll, pitch]}]", "no pair 'yaw'");
  rejects("processes: [{id: Bad-Id, pairs: [roll, pitch]}]", "a-z, 0-9 and _");
  rejects("processes: [{id: a, pairs: [roll, pitch], host: x}]", "unknown key");
}

// Hosting pairs in separate processes is only sound because pairs share nothing: a bank of
// one pair must produce exactly the residuals and alarms of that pair in the full bank.
TEST(PairSubset, APairAloneBehavesExactlyAsInTheFullBank) {
  const DetectorBankConfig all = load_detector_setup(ConfigNode::parse(kTwoPairs)).bank;
  DetectorBank full(all);
  DetectorBank pitch_only(select_pairs(all, {"pitch"}));
  SignalFrame f;
  f.signals = {{"roll", 0, 0, true}, {"pitch", 0, 0, true}};
  int alarms = 0;
  for (int t = 0; t < 600; ++t) {
    f.stamp_ns = t * 50'000'000LL;
    const double cmd = 5.0 * std::sin(0.05 * t) + (t % 37 == 0 ? 3.0 : 0.0);
    f.signals[0] = {"roll", 2.0 * std::cos(0.03 * t), std::cos(0.03 * t - 0.2), t % 50 != 7};
    f.signals[1] = {"pitch", cmd, (t < 400 ? 0.8 : 0.2) * cmd + 0.01 * std::sin(1.3 * t), true};
    const FrameResult& a = full.step(f);
    const PairResidual ra = a.residuals[1];
    std::vector<AlarmEvent> ea;
    for (const AlarmEvent& e : a.events) {
      if (e.pair == 1) ea.push_back(e);
    }
    const FrameResult& b = pitch_only.step(f);
    ASSERT_EQ(b.residuals[0].error, ra.error) << "t = " << t;
    ASSERT_EQ(b.residuals[0].statistic, ra.statistic) << "t = " << t;
    ASSERT_EQ(b.events.size(), ea.size()) << "t = " << t;
    for (std::size_t i = 0; i < ea.size(); ++i) EXPECT_EQ(b.events[i].stamp_ns, ea[i].stamp_ns);
    alarms += static_cast<int>(b.events.size());
  }
  EXPECT_GT(alarms, 0) << "the gain drop at t = 400 should raise the pitch alarm";
}

TEST(NameList, SplitsTrimsAndRefusesEmptyItems) {
  EXPECT_EQ(split_names("thrust, sideforce ,pitch_oe"), (std::vector<std::string>{"thrust", "sideforce", "pitch_oe"}));
  EXPECT_EQ(split_names("a"), std::vector<std::string>{"a"});
  EXPECT_THROW(split_names(""), std::invalid_argument);
  EXPECT_THROW(split_names("a,,b"), std::invalid_argument);
  EXPECT_THROW(split_names("a,"), std::invalid_argument);
}


TEST(FrameDecimator, AFastSourceIsThinnedToTheConfiguredRateAndALogAtTheRateIsNot) {
  constexpr std::int64_t kPeriod = 20'000'000;  // 50 Hz
  FrameDecimator fast(kPeriod);
  int used = 0;
  for (std::int64_t k = 0; k < 250; ++k) {  // 1 s at 250 Hz
    const std::int64_t stamp = k * 4'000'000;
    if (!fast.skip(stamp)) {
      fast.used(stamp);
      ++used;
    }
  }
  EXPECT_EQ(used, 50);
  FrameDecimator log(kPeriod);
  for (std::int64_t k = 0; k < 50; ++k) {  // a flight log at about the rate, jittered
    const std::int64_t stamp = k * kPeriod + (k % 2 ? 3'000'000 : -3'000'000);
    EXPECT_FALSE(log.skip(stamp)) << k;
    log.used(stamp);
  }
}

// Found by review for tests/fuzz/fuzz_topic_signal_frame: a frame stamped near INT64_MIN,
// then one stamped far ahead, made the spacing's signed subtraction overflow (undefined
// behaviour). The spacing is the exact difference whenever it fits and a huge one
// otherwise: such a frame is used, not skipped.
TEST(FrameDecimator, StampsAtTheEndsOfTheRangeDoNotOverflow) {
  FrameDecimator d(20'000'000);
  d.used(std::numeric_limits<std::int64_t>::min());
  EXPECT_FALSE(d.skip(std::numeric_limits<std::int64_t>::max()));
  d.used(std::numeric_limits<std::int64_t>::max());
  EXPECT_FALSE(d.skip(std::numeric_limits<std::int64_t>::max()));  // not after: the bank's to reject
}

}  // namespace
}  // namespace vtol::detection
