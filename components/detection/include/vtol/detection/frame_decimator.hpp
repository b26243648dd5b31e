// Which good frames the detector node steps through its bank when the source is faster
// than the configuration's frame rate (frame_rate_hz): the models are fitted per sample at
// that rate, so from a clearly faster source (sensing publishes at the control rate) the
// frames between the rate's ticks are skipped. Jittered frames at about the rate, as in a
// flight log, are all used. It judges only spacing; a stamp that does not increase is the
// bank's to reject.
//
// Stamps come off the network: any two int64 may meet, so their difference is taken
// without signed overflow (exact whenever it fits, as every real pair of stamps does).
#pragma once

#include <cstdint>

namespace vtol::detection {

class FrameDecimator {
 public:
  // frame_period_ns <= 0: every frame is used.
  explicit FrameDecimator(std::int64_t frame_period_ns) : period_ns_(static_cast<double>(frame_period_ns)) {}

  // True for a good frame to acknowledge without stepping it (between the rate's ticks).
  bool skip(std::int64_t stamp_ns) {
    if (period_ns_ <= 0.0 || !used_any_ || stamp_ns <= last_input_stamp_ns_) return false;
    // The input's frame spacing, averaged.
    const double spacing_ns = difference_ns(stamp_ns, last_input_stamp_ns_);
    input_spacing_ns_ = input_spacing_ns_ > 0.0 ? 0.9 * input_spacing_ns_ + 0.1 * spacing_ns : spacing_ns;
    last_input_stamp_ns_ = stamp_ns;
    if (input_spacing_ns_ > 0.6 * period_ns_) return false;
    return difference_ns(stamp_ns, last_used_stamp_ns_) < period_ns_ - 0.5 * input_spacing_ns_;
  }

  // How many frames after the one stamped `stamp_ns` the next one to use comes, if frames go
  // on one every `spacing_ns` (exact for the plant's clock, one frame per control step): 1
  // when the next frame is used; `limit` when none of the next `limit` would be. Nothing is
  // changed: the decisions of skip() on those frames, made on a copy.
  int frames_until_use(std::int64_t stamp_ns, std::int64_t spacing_ns, int limit) const {
    FrameDecimator ahead = *this;
    for (int i = 1; i < limit; ++i) {
      if (!ahead.skip(stamp_ns + static_cast<std::int64_t>(i) * spacing_ns)) return i;
    }
    return limit;
  }

  // The frame stamped `stamp_ns` went through the bank.
  void used(std::int64_t stamp_ns) {
    used_any_ = true;
    last_used_stamp_ns_ = stamp_ns;
    last_input_stamp_ns_ = stamp_ns;
  }

 private:
  static double difference_ns(std::int64_t a, std::int64_t b) {
    std::int64_t d = 0;
    if (!__builtin_sub_overflow(a, b, &d)) return static_cast<double>(d);
    return static_cast<double>(a) - static_cast<double>(b);
  }

  double period_ns_;
  bool used_any_ = false;
  std::int64_t last_used_stamp_ns_ = 0;   // frame last stepped through the bank
  std::int64_t last_input_stamp_ns_ = 0;  // frame last seen, stepped or skipped
  double input_spacing_ns_ = 0.0;         // average spacing of the input's frames
};

}  // namespace vtol::detection
