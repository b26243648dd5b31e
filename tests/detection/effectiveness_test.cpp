// Effectiveness channel (gain estimated in turns, judged against its own history), regime
// conditions (no learning, no alarm outside the modelled regime) and their configuration.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "vtol/detection/detection_config.hpp"
#include "vtol/detection/detector_bank.hpp"
#include "vtol/detection/effectiveness_estimator.hpp"

namespace vtol::detection {
namespace {

EffectivenessConfig roll_like() {
  EffectivenessConfig c;
  c.delay_samples = 4;
  c.excitation_min = 5.0;
  c.fast_memory_samples = 40;
  c.reference_memory_samples = 1200;
  c.min_rms = 7.0;
  return c;
}

// A roll command error (deg) that alternates 20 s turns (+-25 deg entries) and straight
// flight (+-1 deg); the roll rate answers it with gain `k` 4 samples later, plus noise.
struct TurningFlight {
  std::mt19937 rng{11};
  std::normal_distribution<double> noise{0.0, 0.5};
  double past[5] = {0, 0, 0, 0, 0};
  double error(int t) const {
    const bool turning = (t / 200) % 2 == 1;
    return turning ? 25.0 * std::sin(0.15 * t) : 1.0 * std::sin(0.3 * t);
  }
  double rate(int t, double k) {
    for (int i = 4; i > 0; --i) past[i] = past[i - 1];
    past[0] = error(t);
    return k * past[4] + noise(rng);
  }
};

TEST(EffectivenessEstimator, RecoversTheGainOnlyInTurnsAndItsRatioHalvesWithHalfTheControlPower) {
  EffectivenessEstimator e(roll_like());
  TurningFlight flight;
  double ratio_healthy_min = 10.0;
  double ratio_after = 0.0;
  bool valid_in_straight_flight = false;
  for (int t = 0; t < 2600; ++t) {
    const double k = t < 2200 ? 1.1 : 0.55;   // half the roll moment from t = 2200 (a turn)
    const double u = flight.error(t);
    const EffectivenessStep s = e.step(flight.rate(t, k), u);
    // Exponential memory: a turn's information fades over a few fast memories (6 s here).
    const bool straight = (t / 200) % 2 == 0 && t % 200 > 120;
    if (straight && s.valid && t > 400) valid_in_straight_flight = true;
    if (s.valid && t > 400 && t < 2200) ratio_healthy_min = std::min(ratio_healthy_min, s.ratio);
    if (t == 2299) {
      ASSERT_TRUE(s.valid);
      ratio_after = s.ratio;
      EXPECT_NEAR(s.current, 0.55, 0.05);
      EXPECT_NEAR(s.reference, 1.0, 0.1);   // 60 s of history: mostly the old gain
      EXPECT_NEAR(s.prediction, s.reference * flight.past[4], 1e-9);
    }
  }
  EXPECT_GT(ratio_healthy_min, 0.9);
  EXPECT_NEAR(ratio_after, 0.55, 0.08);
  EXPECT_FALSE(valid_in_straight_flight) << "straight flight carries no information about the gain";
}

TEST(EffectivenessEstimator, TheDelayMattersAndBadSamplesAreRefused) {
  EffectivenessConfig right = roll_like();
  EffectivenessConfig wrong = roll_like();
  wrong.delay_samples = 0;
  EffectivenessEstimator a(right), b(wrong);
  TurningFlight flight;
  EffectivenessStep sa, sb;
  for (int t = 0; t < 400; ++t) {
    const double u = flight.error(t);
    const double y = flight.rate(t, 1.0);
    sa = a.step(y, u);
    sb = b.step(y, u);
  }
  ASSERT_TRUE(sa.valid && sb.valid);
  EXPECT_NEAR(sa.current, 1.0, 0.02);
  EXPECT_LT(sb.current, 0.9);   // a regressor 0.2 s off explains less
  EXPECT_FALSE(a.step(std::nan(""), 1.0).valid);
  EXPECT_EQ(a.rejected(), 1);
  EffectivenessConfig bad = roll_like();
  bad.reference_memory_samples = 10;
  EXPECT_THROW(EffectivenessEstimator{bad}, std::invalid_argument);
}

const char* kChannels = R"(
frame_rate_hz: 20
defaults: {settle_s: 5, stabilisation_s: 5, persistence_s: 1.0, threshold: 0.5}
pairs:
  - name: roll_effect
    model: effectiveness
    output: p.measured
    inputs: [{signal: roll.error, delay: 4}]
    excitation_min: 5
    min_rms: 7
    fast_memory_s: 2
    reference_memory_s: 60
    freeze_when_alarmed: true
)";

// With the reference frozen while alarmed, the fault is not learnt as the new normal: neither
// the straight flight after the faulty turn nor the next faulty turn clears the alarm.
TEST(EffectivenessChannel, RaisesWhenTheGainHalvesInATurnAndHoldsThroughStraightFlight) {
  const DetectorSetup setup = load_detector_setup(ConfigNode::parse(kChannels));
  const PairDetectorConfig& c = setup.bank.pairs[0];
  EXPECT_EQ(c.model, ChannelModel::effectiveness);
  EXPECT_EQ(c.effectiveness.delay_samples, 4);
  EXPECT_EQ(c.effectiveness.fast_memory_samples, 40);
  EXPECT_EQ(c.effectiveness.reference_memory_samples, 1200);
  DetectorBank bank(setup.bank);
  TurningFlight flight;
  SignalFrame f;
  f.signals = {{"roll", 0, 0, true}, {"p", 0, 0, true}};
  int raised_at = -1;
  int cleared = 0;
  for (int t = 0; t < 3000; ++t) {
    const double k = t < 2200 ? 1.0 : 0.45;
    f.stamp_ns = t * 50'000'000LL;
    const double err = flight.error(t);
    f.signals[0] = {"roll", err, 0.0, true};   // roll.error = commanded - measured
    f.signals[1] = {"p", 0.0, flight.rate(t, k), true};
    for (const AlarmEvent& e : bank.step(f).events) {
      if (e.raised && raised_at < 0) raised_at = t;
      if (!e.raised) ++cleared;
    }
  }
  EXPECT_GE(raised_at, 2200);
  EXPECT_LE(raised_at, 2200 + 60) << "within 3 s of the onset in a turn";
  EXPECT_EQ(cleared, 0) << "the alarm was cleared: the fault was learnt or straight flight counted";
}

const char* kRegime = R"(
frame_rate_hz: 10
defaults: {forgetting: 0.99, threshold: 4, stabilisation_s: 5, persistence_s: 0.3, na: 0, bias: true,
           window_s: 0.5, scale_memory_s: 30, clip_sigma: 3}
pairs:
  - name: fx
    output: fx.measured
    inputs: [{signal: cmd.commanded, nb: 1}]
    direction: below
    regime: [{signal: pitch.commanded, max_abs: 15, hold_s: 2}]
)";

// fx follows the command until a manoeuvre (|pitch command| 20 deg) during which it drops as
// if the engine had quit; outside the regime that must neither alarm nor be learnt.
int first_alarm(bool manoeuvre_drops_fx, bool pitch_signal_present, int drop_at) {
  DetectorBank bank(load_detector_setup(ConfigNode::parse(kRegime)).bank);
  SignalFrame f;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int t = 0; t < 1200; ++t) {
    const bool manoeuvre = t >= 600 && t < 650;
    const double cmd = std::sin(0.02 * t);
    double fx = 0.8 * cmd + 1.0 + noise(rng);
    if ((manoeuvre && manoeuvre_drops_fx) || t >= drop_at) fx -= 2.0;
    f.stamp_ns = t * 100'000'000LL;
    f.signals = {{"fx", 0, fx, true}, {"cmd", cmd, 0, true}, {"pitch", manoeuvre ? 20.0 : 2.0, 0, pitch_signal_present}};
    for (const AlarmEvent& e : bank.step(f).events) {
      if (e.raised) return t;
    }
  }
  return -1;
}

TEST(RegimeCondition, NoAlarmAndNoLearningOutsideTheRegimeYetAFaultAfterItIsFound) {
  EXPECT_EQ(first_alarm(true, true, 100000), -1) << "the drop inside the manoeuvre raised an alarm";
  const int after = first_alarm(true, true, 900);
  EXPECT_GE(after, 900);
  EXPECT_LE(after, 910) << "the manoeuvre was learnt or the fault after it is hidden";
  // Without the regime signal the channel cannot show its regime holds: it stays silent.
  EXPECT_EQ(first_alarm(false, false, 900), -1);
}

TEST(RegimeCondition, HoldKeepsTheChannelOutForItsDuration) {
  // A drop at 652, 0.2 s after the manoeuvre, falls inside the 2 s hold and is not scored;
  // the fault persists, so it is found once the hold ends (t = 670).
  const int t = first_alarm(false, true, 652);
  EXPECT_GE(t, 670);
  EXPECT_LE(t, 680);
}

TEST(RegimeCondition, AMinimumGatesTheChannelBelowIt) {
  // The same manoeuvre expressed as a floor: the regime is |pitch| >= 1 (2 outside the
  // manoeuvre, 0.5 inside it), defaulted for every pair. The drop inside is ignored, the
  // fault after it found.
  std::string text = kRegime;
  text.replace(text.find("    regime: [{signal: pitch.commanded, max_abs: 15, hold_s: 2}]\n"), 65, "");
  text.replace(text.find("clip_sigma: 3}"), 14, "clip_sigma: 3,\n           regime: [{signal: pitch.commanded, min_abs: 1, hold_s: 2}]}");
  DetectorBank bank(load_detector_setup(ConfigNode::parse(text)).bank);
  SignalFrame f;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.05);
  int first = -1;
  for (int t = 0; t < 1200 && first < 0; ++t) {
    const bool manoeuvre = t >= 600 && t < 650;
    const double cmd = std::sin(0.02 * t);
    double fx = 0.8 * cmd + 1.0 + noise(rng);
    if (manoeuvre || t >= 900) fx -= 2.0;
    f.stamp_ns = t * 100'000'000LL;
    f.signals = {{"fx", 0, fx, true}, {"cmd", cmd, 0, true}, {"pitch", manoeuvre ? 0.5 : 2.0, 0, true}};
    for (const AlarmEvent& e : bank.step(f).events) {
      if (e.raised && first < 0) first = t;
    }
  }
  EXPECT_GE(first, 900) << "the drop inside the manoeuvre raised an alarm";
  EXPECT_LE(first, 910);
  // A floor at or above the ceiling is a config error.
  std::string inverted = kRegime;
  inverted.replace(inverted.find("max_abs: 15"), 11, "min_abs: 20, max_abs: 15");
  EXPECT_THROW(load_detector_setup(ConfigNode::parse(inverted)), ConfigError);
}

TEST(EffectivenessConfig, ErrorsNameTheField) {
  std::string two_inputs = kChannels;
  two_inputs.replace(two_inputs.find("[{signal: roll.error, delay: 4}]"), 31,
                     "[{signal: roll.error}, {signal: p.commanded}]");
  EXPECT_THROW(load_detector_setup(ConfigNode::parse(two_inputs)), ConfigError);
  std::string bad_model = kChannels;
  bad_model.replace(bad_model.find("model: effectiveness"), 20, "model: neural");
  try {
    load_detector_setup(ConfigNode::parse(bad_model, "x.yaml"));
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "pairs[0].model");
  }
  std::string short_reference = kChannels;
  short_reference.replace(short_reference.find("reference_memory_s: 60"), 22, "reference_memory_s: 1");
  EXPECT_THROW(load_detector_setup(ConfigNode::parse(short_reference)), ConfigError);
}

}  // namespace
}  // namespace vtol::detection
