// The detector node: a DetectorBank bound to the bus (the DDS shell of components/detection).
//
//   SignalFrame k --edge checks, from_message--> DetectorBank::step --> PairResidual k (one per pair)
//                                                                  \--> Alarm (raised / cleared)
//               --> StepAck k after the outputs of k are written (when a lockstep id is set)
//   SimStep final_step --> stop once the frame of that step is handled (or a grace period passed)
//   ComponentStatus: frame and rejection counters, at start, on each rejection, every status
//   period, and at stop
//
// Bad frames (pair count or name malformed, a non-finite number in a valid pair, a stamp that
// does not increase) are rejected, counted, logged and acknowledged, never stepped. A frame
// with the same step and stamp as the last handled one is a re-send (the producer's barrier
// timed out): its outputs are written again and acknowledged, nothing is recomputed. Gaps
// in header.step (frames lost before they reached us) are counted. One thread: the caller's.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vtol/common/endpoint.hpp"
#include "vtol/common/lockstep.hpp"
#include "vtol/common/log.hpp"
#include "vtol/common/waitset.hpp"
#include "vtol/detection/detector_bank.hpp"

namespace vtol::detection {

struct DetectorNodeOptions {
  std::string id = "detector";       // header.source and ComponentStatus.component
  std::string lockstep_id;           // StepAck component name; empty: no acknowledgements
  double status_period_s = 1.0;      // ComponentStatus at most this often while counters change
  double final_grace_s = 2.0;        // after a final SimStep, wait this long for its frame
  // The configuration's frame period (frame_rate_hz). From a source clearly faster (sensing
  // publishes at the control rate) good frames between its ticks are acknowledged and
  // skipped. 0: use every frame.
  std::int64_t frame_period_ns = 0;
};

struct DetectorNodeCounters {
  long frames = 0;               // SignalFrame samples taken
  long accepted = 0;             // stepped through the bank
  long rejected_malformed = 0;   // pair count or name outside the topic's bounds
  long rejected_non_finite = 0;  // NaN or Inf in a valid pair
  long rejected_stamp = 0;       // stamp not increasing
  long repeated = 0;             // re-sent frames answered without recomputing
  long missed_steps = 0;         // header.step gaps
  long decimated = 0;            // frames between the configured rate's ticks, acknowledged only
  long alarms_raised = 0;
  long rejected() const { return rejected_malformed + rejected_non_finite + rejected_stamp; }
};

class DetectorNode {
 public:
  // Creates every endpoint; throws std::invalid_argument on an invalid bank configuration.
  DetectorNode(bus::Participant& participant, const DetectorBankConfig& bank, DetectorNodeOptions options);

  // Waits up to `timeout_s` for input, handles everything that arrived. Returns false once
  // the node is done (final step handled, or its grace period passed).
  bool spin_once(double timeout_s);
  // spin_once until done or a shutdown signal; publishes the final status.
  void run();

  const DetectorNodeCounters& counters() const { return counters_; }
  const DetectorBank& bank() const { return bank_; }
  // One line: "frames N accepted N rejected R (malformed a, non-finite b, stamp c) repeated r missed m alarms k
  // decimated d".
  std::string summary() const;

 private:
  void handle_frame(const vtol_msg_SignalFrame& message);
  bool skip_for_rate(std::int64_t stamp_ns);  // a good frame between the configured rate's ticks
  void publish_outputs(const FrameResult& result, std::uint64_t step);
  void resend_outputs();
  void reject(const char* reason, std::uint64_t step);
  void publish_status(vtol_msg_ComponentState state);
  void acknowledge(std::uint64_t step);

  DetectorNodeOptions options_;
  Log log_;
  DetectorBank bank_;
  bus::Reader<vtol_msg_SignalFrame> frames_;
  bus::Reader<vtol_msg_SimStep> steps_;
  bus::Writer<vtol_msg_PairResidual> residual_writer_;
  bus::Writer<vtol_msg_Alarm> alarm_writer_;
  bus::Writer<vtol_msg_ComponentStatus> status_writer_;
  std::unique_ptr<bus::StepAcknowledger> ack_;
  bus::WaitSet waitset_;

  SignalFrame frame_;                              // reused: no allocation per frame
  std::vector<vtol_msg_PairResidual> residuals_;   // outputs of the last handled frame
  std::vector<vtol_msg_Alarm> alarms_;
  std::size_t alarm_count_ = 0;
  bool handled_any_ = false;
  bool used_any_ = false;
  std::int64_t last_used_stamp_ns_ = 0;   // frame last stepped through the bank
  std::int64_t last_input_stamp_ns_ = 0;  // frame last seen, stepped or skipped
  double input_spacing_ns_ = 0.0;         // average spacing of the input's frames
  std::uint64_t last_step_ = 0;
  std::int64_t last_stamp_ns_ = 0;

  bool final_seen_ = false;
  std::uint64_t final_step_ = 0;
  std::chrono::steady_clock::time_point final_deadline_;
  std::chrono::steady_clock::time_point next_status_;
  long status_frames_ = -1;                        // counters_.frames at the last status
  DetectorNodeCounters counters_;
};

}  // namespace vtol::detection
