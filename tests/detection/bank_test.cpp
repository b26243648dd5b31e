// Detector bank and its config: angle wrap-around, name resolution, missing and out-of-order
// input, alarm events, and errors that name the field.
#include <gtest/gtest.h>

#include <cmath>

#include "vtol/detection/detection_config.hpp"
#include "vtol/detection/detector_bank.hpp"

namespace vtol::detection {
namespace {

TEST(Angle, WrapMapsIntoHalfOpenRange) {
  EXPECT_DOUBLE_EQ(wrap_angle(190.0, 360.0), -170.0);
  EXPECT_DOUBLE_EQ(wrap_angle(-190.0, 360.0), 170.0);
  EXPECT_DOUBLE_EQ(wrap_angle(180.0, 360.0), -180.0);
  EXPECT_NEAR(wrap_angle(3.5 * M_PI, 2 * M_PI), -0.5 * M_PI, 1e-12);
  AngleUnwrapper u(360.0);
  EXPECT_DOUBLE_EQ(u.update(170.0), 170.0);
  EXPECT_DOUBLE_EQ(u.update(-175.0), 185.0);
  EXPECT_DOUBLE_EQ(u.update(-150.0), 210.0);
}

const char* kYawConfig = R"(
frame_rate_hz: 20
angles: {yaw: deg}
pairs:
  - name: yaw
    output: yaw.measured
    inputs: [{signal: yaw.commanded, nb: 2}]
    na: 1
    bias: true
    forgetting: 0.99
    threshold: 5
)";

// A yaw that turns steadily through +-180 deg, commanded 2 deg ahead. Returns the largest
// |prediction error| after the model settled.
double largest_yaw_error(bool declare_angle) {
  std::string text = kYawConfig;
  if (!declare_angle) text.replace(text.find("angles: {yaw: deg}"), 18, "");
  const DetectorSetup setup = load_detector_setup(ConfigNode::parse(text));
  DetectorBank bank(setup.bank);
  SignalFrame frame;
  frame.signals.resize(1);
  frame.signals[0].name = "yaw";
  double worst = 0.0;
  for (int t = 0; t < 4000; ++t) {
    const double heading = 0.5 * t;  // deg, continuous; wraps every 720 samples
    frame.stamp_ns = t * 50'000'000LL;
    frame.signals[0].measured = wrap_angle(heading, 360.0);
    frame.signals[0].commanded = wrap_angle(heading + 2.0, 360.0);
    const FrameResult& r = bank.step(frame);
    if (t > 500 && r.residuals[0].valid) worst = std::max(worst, std::abs(r.residuals[0].error));
  }
  return worst;
}

TEST(DetectorBank, YawThroughPlusMinus180HasNoSpikeWhenDeclaredAnAngle) {
  EXPECT_LT(largest_yaw_error(true), 0.5);
  EXPECT_GT(largest_yaw_error(false), 100.0);  // the wrap is what the declaration removes
}

const char* kPairConfig = R"(
frame_rate_hz: 10
defaults: {forgetting: 0.995, threshold: 4, stabilisation_s: 5, persistence_s: 0.3, na: 1, bias: true}
pairs:
  - name: pitch
    output: pitch.measured
    inputs: [{signal: pitch.commanded, nb: 1, delay: 1}]
)";

TEST(DetectorBank, ConvertsSecondsToSamplesAndAppliesDefaults) {
  const DetectorSetup s = load_detector_setup(ConfigNode::parse(kPairConfig));
  ASSERT_EQ(s.bank.pairs.size(), 1u);
  const PairDetectorConfig& p = s.bank.pairs[0];
  EXPECT_EQ(p.monitor.stabilisation_samples, 50);
  EXPECT_EQ(p.monitor.persistence_samples, 3);
  EXPECT_EQ(p.arx.inputs[0].delay, 1);
  EXPECT_DOUBLE_EQ(p.rls.forgetting, 0.995);
}

TEST(DetectorBank, RaisesOnAStuckOutputAndCountsMissingAndOutOfOrderInput) {
  DetectorBank bank(load_detector_setup(ConfigNode::parse(kPairConfig)).bank);
  SignalFrame frame;
  frame.signals = {{"other", 0.0, 0.0, true}, {"pitch", 0.0, 0.0, true}};
  double measured = 0.0;
  std::int64_t raised_at = -1;
  for (int t = 0; t < 600; ++t) {
    const double commanded = 10.0 * std::sin(0.05 * t);
    // First-order response to the command; from t = 400 the output is stuck at its value.
    if (t < 400) measured = 0.7 * measured + 0.3 * frame.signals[1].commanded;
    frame.stamp_ns = t * 100'000'000LL;
    frame.signals[1].commanded = commanded;
    frame.signals[1].measured = measured;
    frame.signals[1].valid = (t != 100);  // one frame without the pair's value
    for (const AlarmEvent& e : bank.step(frame).events) {
      if (e.raised && raised_at < 0) raised_at = t;
    }
  }
  EXPECT_GE(raised_at, 400);
  EXPECT_LE(raised_at, 410);
  EXPECT_EQ(bank.missing_samples(0), 1);
  frame.stamp_ns = 0;  // goes back in time
  EXPECT_FALSE(bank.step(frame).accepted);
  EXPECT_EQ(bank.rejected_frames(), 1);
}

TEST(DetectionConfig, ErrorsNameFileLineAndField) {
  const std::string bad = std::string(kPairConfig).replace(std::string(kPairConfig).find("pitch.measured"), 14,
                                                           "pitch.velocity");
  try {
    load_detector_setup(ConfigNode::parse(bad, "pairs.yaml"));
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "pairs.yaml");
    EXPECT_EQ(e.field(), "pairs[0].output");
    EXPECT_GT(e.line(), 0);
  }
  const std::string no_threshold = R"(
frame_rate_hz: 10
pairs: [{name: a, output: a.measured, inputs: [], na: 1, forgetting: 0.99}]
)";
  EXPECT_THROW(load_detector_setup(ConfigNode::parse(no_threshold)), ConfigError);
}

}  // namespace
}  // namespace vtol::detection

namespace vtol::detection {
namespace {

TEST(DetectionConfig, RepositoryConfigurationsLoadAndBuildABank) {
  for (const char* name : {"config/detection/tiltrotor.yaml", "config/detection/alfa.yaml",
                           "config/detection/alfa_faithful.yaml"}) {
    SCOPED_TRACE(name);
    const ConfigNode root = ConfigNode::load_file(std::string(VTOL_SOURCE_DIR) + "/" + name);
    const DetectorSetup s = load_detector_setup(root["detector"]);
    EXPECT_GE(s.bank.pairs.size(), 3u);
    EXPECT_NO_THROW(DetectorBank bank(s.bank));
  }
}

}  // namespace
}  // namespace vtol::detection

namespace vtol::detection {
namespace {

TEST(InputShape, HingesAndMagnitude) {
  EXPECT_DOUBLE_EQ((InputTransform{InputShape::linear, 5.0}).apply(-2.0), -2.0);
  EXPECT_DOUBLE_EQ((InputTransform{InputShape::above, 5.0}).apply(7.0), 2.0);
  EXPECT_DOUBLE_EQ((InputTransform{InputShape::above, 5.0}).apply(3.0), 0.0);
  EXPECT_DOUBLE_EQ((InputTransform{InputShape::below, -5.0}).apply(-8.0), -3.0);
  EXPECT_DOUBLE_EQ((InputTransform{InputShape::below, -5.0}).apply(0.0), 0.0);
  EXPECT_DOUBLE_EQ((InputTransform{InputShape::magnitude, 1.0}).apply(-1.0), 2.0);
}

// A response that saturates beyond a command of 4 (an autopilot at full throttle): the model
// with a hinge input at the knee fits it, the linear one cannot.
double rms_error(const char* inputs) {
  const std::string text = std::string(R"(
frame_rate_hz: 10
defaults: {forgetting: 0.999, threshold: 1000, na: 0, bias: true}
pairs:
  - {name: p, output: s.measured, inputs: )") + inputs + "}\n";
  DetectorBank bank(load_detector_setup(ConfigNode::parse(text)).bank);
  SignalFrame frame;
  frame.signals = {{"s", 0.0, 0.0, true}};
  double sum = 0.0;
  int n = 0;
  for (int t = 0; t < 3000; ++t) {
    const double u = 6.0 * std::sin(0.013 * t) + 2.0 * std::sin(0.07 * t);
    frame.stamp_ns = t * 100'000'000LL;
    frame.signals[0].commanded = u;
    frame.signals[0].measured = 0.5 * std::min(u, 4.0);
    const PairResidual& r = bank.step(frame).residuals[0];
    if (t > 1000 && r.valid) {
      sum += r.error * r.error;
      ++n;
    }
  }
  return std::sqrt(sum / n);
}

TEST(InputShape, AHingeLetsALinearModelBendAtTheKnee) {
  const double linear = rms_error("[{signal: s.commanded, nb: 1}]");
  const double hinged = rms_error("[{signal: s.commanded, nb: 1}, {signal: s.commanded, nb: 1, above: 4}]");
  EXPECT_GT(linear, 0.1);
  EXPECT_LT(hinged, 0.01 * linear);
}

TEST(InputShape, ConfigurationErrorsNameTheField) {
  const auto fails = [](const std::string& input, const std::string& expect) {
    const std::string text = "frame_rate_hz: 10\npairs:\n  - {name: p, output: s.measured, na: 0, bias: true, forgetting: 0.99, "
                             "threshold: 3, inputs: [" + input + "]}\n";
    try {
      load_detector_setup(ConfigNode::parse(text, "shape.yaml"));
      ADD_FAILURE() << "expected a ConfigError for " << input;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
  };
  fails("{signal: s.commanded, nb: 1, above: 1, below: 0}", "at most one of above, below, magnitude");
  fails("{signal: s.commanded, nb: 1, above: fast}", "above");
  const DetectorSetup ok = load_detector_setup(ConfigNode::parse(
      "frame_rate_hz: 10\npairs:\n  - {name: p, output: s.measured, na: 0, forgetting: 0.99, threshold: 3, direction: below,"
      " contradiction_hold_s: 2, inputs: [{signal: s.commanded, nb: 1}, {signal: s.commanded, nb: 1, below: -2}]}\n"));
  ASSERT_EQ(ok.bank.pairs[0].shapes.size(), 2u);
  EXPECT_EQ(ok.bank.pairs[0].shapes[1].shape, InputShape::below);
  EXPECT_DOUBLE_EQ(ok.bank.pairs[0].shapes[1].knee, -2.0);
  EXPECT_EQ(ok.bank.pairs[0].monitor.contradiction_hold_samples, 20);
  try {
    load_detector_setup(ConfigNode::parse("frame_rate_hz: 10\npairs:\n  - {name: p, output: s.measured, na: 1, forgetting: 0.99,"
                                          " threshold: 3, contradiction_hold_s: 2, inputs: []}\n"));
    ADD_FAILURE() << "a two-sided monitor cannot hold on a contradiction";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("contradiction_hold_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vtol::detection
