// The detector node: a DetectorBank on the component host (the DDS shell of
// components/detection).
//
//   SignalFrame k --edge checks, from_message--> DetectorBank::step --> PairResidual k (one per pair)
//                                                                  \--> Alarm (raised / cleared)
//   StepAck k, the final step, the `ready` line: the component host's
//   ComponentStatus: frame and rejection counters, at start, on each rejection, every status
//   period of simulation time, and at stop
//
// Bad frames (pair count or name malformed, a non-finite number in a valid pair, a stamp that
// does not increase) are rejected, counted, logged and acknowledged, never stepped. Frames
// between the ticks of the configuration's frame rate are skipped (RateLimitedBank) and, on
// the plant's clock, not acknowledged: each StepAck names the step of the next frame to use
// (next_consumed_step), the plant waits for the detector there only. A
// re-sent frame (the producer's barrier timed out) has its outputs written again, nothing
// recomputed. Gaps in header.step (frames lost before they reached us) are counted.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vtol/common/component_host.hpp"
#include "vtol/detection/detector_bank.hpp"
#include "vtol/detection/rate_limited_bank.hpp"

namespace vtol::detection {

struct DetectorNodeCounters {
  long frames = 0;               // SignalFrame samples taken
  long accepted = 0;             // stepped through the bank
  long rejected_malformed = 0;   // pair count or name outside the topic's bounds
  long rejected_non_finite = 0;  // NaN or Inf in a valid pair
  long rejected_stamp = 0;       // stamp not increasing
  long missed_steps = 0;         // header.step gaps
  long decimated = 0;            // frames between the configured rate's ticks, acknowledged only
  long alarms_raised = 0;
  long rejected() const { return rejected_malformed + rejected_non_finite + rejected_stamp; }
};

class DetectorNode final : public bus::StepComponent {
 public:
  // Creates every endpoint; throws std::invalid_argument on an invalid bank configuration.
  // frame_rate_hz: the configuration's frame rate. From a source clearly faster (sensing
  // publishes at the control rate) good frames between its ticks are acknowledged and
  // skipped (RateLimitedBank). 0: use every frame.
  DetectorNode(bus::Participant& participant, const DetectorBankConfig& bank, bus::HostOptions options,
               double frame_rate_hz);
  int run() { return host_.run(*this); }

  void step(const bus::StepContext& ctx) override;
  void resend(const bus::StepContext& ctx) override;
  // The step of the next frame the bank will use, when frames come one per step at a constant
  // spacing (the plant's clock); else the next step. The plant waits for it only there.
  std::uint64_t next_consumed_step(const bus::StepContext& ctx) const override;
  bus::ComponentHealth health() const override;

  const DetectorNodeCounters& counters() const { return counters_; }
  const DetectorBank& bank() const { return bank_.bank(); }
  // One line: "frames N accepted N rejected R (malformed a, non-finite b, stamp c) repeated r missed m alarms k
  // decimated d".
  std::string summary() const;

 private:
  void publish_outputs(const FrameResult& result, std::uint64_t step);
  void reject(const char* reason, std::uint64_t step);

  bus::ComponentHost host_;
  RateLimitedBank bank_;
  bus::StepInput<vtol_msg_SignalFrame>& frames_;
  bus::Writer<vtol_msg_PairResidual> residual_writer_;
  bus::Writer<vtol_msg_Alarm> alarm_writer_;

  SignalFrame frame_;                              // reused: no allocation per frame
  std::vector<vtol_msg_PairResidual> residuals_;   // outputs of the last handled frame
  std::vector<vtol_msg_Alarm> alarms_;
  std::size_t alarm_count_ = 0;
  bool handled_any_ = false;
  std::uint64_t last_step_ = 0;
  std::int64_t last_stamp_ns_ = 0;
  // The frames' clock: spacing of the last two steps, and whether the two before agreed.
  bool clock_any_ = false;
  std::int64_t clock_spacing_ns_ = 0;
  std::int64_t regular_spacing_ns_ = 0;  // 0: not one frame per step at a constant spacing
  DetectorNodeCounters counters_;
};

}  // namespace vtol::detection
