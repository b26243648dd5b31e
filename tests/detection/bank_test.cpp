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
