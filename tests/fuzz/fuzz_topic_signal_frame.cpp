// Fuzz target: a sequence of SignalFrame samples at the detector node's edge, handled as
// DetectorNode::handle_frame does: converted and checked (vtol::from_message),
// thinned to the configured frame rate (FrameDecimator), stepped through the detector bank
// of config/detection/tiltrotor.yaml.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "vtol/common/config.hpp"
#include "vtol/detection/detection_config.hpp"
#include "vtol/detection/detector_bank.hpp"
#include "vtol/detection/frame_decimator.hpp"
#include "vtol/common/signal_frame_message.hpp"

namespace {
const vtol::detection::DetectorSetup& setup() {
  static const vtol::detection::DetectorSetup s = vtol::detection::load_detector_setup(
      vtol::ConfigNode::load_file(vtol::fuzz::repo_path("config/detection/tiltrotor.yaml"))["detector"]);
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace vtol::detection;
  using vtol::FrameCheck;
  DetectorBank bank(setup().bank);
  FrameDecimator decimator(static_cast<std::int64_t>(std::llround(1e9 / setup().frame_rate_hz)));
  vtol::SignalFrame frame;
  vtol::fuzz::for_each_sample(data, size, [&](const std::uint8_t* bytes, std::size_t n) {
    vtol_msg_SignalFrame message;
    if (!vtol::fuzz::sample_from_cdr(bytes, n, vtol_msg_SignalFrame_desc, message)) return;
    if (vtol::from_message(message, frame) != FrameCheck::ok || decimator.skip(message.header.stamp_ns)) return;
    if (bank.step(frame).accepted) decimator.used(message.header.stamp_ns);
  });
  return 0;
}
