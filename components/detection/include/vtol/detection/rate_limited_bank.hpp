// A detector bank fed at its configured frame rate: what a vtol-detector process and the
// in-process loop both run per SignalFrame, so the two see the same alarms.
//
// Frames from a source clearly faster than the configuration's rate (sensing publishes at
// the control rate) are decimated: the models are fitted per sample at that rate (ARX
// orders, forgetting factor, windows), so frames between the rate's ticks are skipped.
// A frame whose stamp does not increase is rejected by the bank and not counted as used.
#pragma once

#include <cstdint>

#include "vtol/common/signal_frame.hpp"
#include "vtol/detection/detector_bank.hpp"
#include "vtol/detection/frame_decimator.hpp"

namespace vtol::detection {

enum class FrameOutcome { kStepped, kDecimated, kRejectedStamp };

class RateLimitedBank {
 public:
  // frame_rate_hz <= 0: every frame is stepped. Throws std::invalid_argument on an invalid
  // bank configuration.
  RateLimitedBank(const DetectorBankConfig& bank, double frame_rate_hz);

  // kStepped: result() holds this frame's residuals and alarm changes.
  FrameOutcome step(const SignalFrame& frame);
  const FrameResult& result() const { return *result_; }
  // Frames after the one stamped `stamp_ns` until the next stepped one, if frames go on one
  // every `spacing_ns` (FrameDecimator::frames_until_use).
  int frames_until_use(std::int64_t stamp_ns, std::int64_t spacing_ns, int limit) const {
    return decimator_.frames_until_use(stamp_ns, spacing_ns, limit);
  }
  const DetectorBank& bank() const { return bank_; }

 private:
  FrameDecimator decimator_;
  DetectorBank bank_;
  const FrameResult* result_ = nullptr;
};

}  // namespace vtol::detection
