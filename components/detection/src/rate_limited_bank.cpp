#include "vtol/detection/rate_limited_bank.hpp"

#include <cmath>

namespace vtol::detection {

namespace {
std::int64_t period_ns(double frame_rate_hz) {
  return frame_rate_hz > 0.0 ? static_cast<std::int64_t>(std::llround(1e9 / frame_rate_hz)) : 0;
}
}  // namespace

RateLimitedBank::RateLimitedBank(const DetectorBankConfig& bank, double frame_rate_hz)
    : decimator_(period_ns(frame_rate_hz)), bank_(bank) {}

FrameOutcome RateLimitedBank::step(const SignalFrame& frame) {
  if (decimator_.skip(frame.stamp_ns)) return FrameOutcome::kDecimated;
  const FrameResult& result = bank_.step(frame);
  if (!result.accepted) return FrameOutcome::kRejectedStamp;
  decimator_.used(frame.stamp_ns);
  result_ = &result;
  return FrameOutcome::kStepped;
}

}  // namespace vtol::detection
