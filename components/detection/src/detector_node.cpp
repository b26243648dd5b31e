// Detector node: SignalFrame in, PairResidual and Alarm out, StepAck and ComponentStatus.
#include "vtol/detection/detector_node.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstring>

#include "vtol/common/shutdown.hpp"
#include "vtol/detection/signal_frame_message.hpp"

namespace vtol::detection {

using Clock = std::chrono::steady_clock;

namespace {
template <std::size_t N>
void copy_text(char (&dst)[N], const std::string& src) {
  std::snprintf(dst, N, "%s", src.c_str());
}
}  // namespace

DetectorNode::DetectorNode(bus::Participant& participant, const DetectorBankConfig& bank, DetectorNodeOptions options)
    : options_(std::move(options)),
      log_(options_.id),
      bank_(bank),
      frames_(participant, "SignalFrame"),
      steps_(participant, "SimStep"),
      residual_writer_(participant, "PairResidual"),
      alarm_writer_(participant, "Alarm"),
      status_writer_(participant, "ComponentStatus"),
      waitset_(participant) {
  if (!options_.lockstep_id.empty()) ack_ = std::make_unique<bus::StepAcknowledger>(participant, options_.lockstep_id);
  waitset_.attach(frames_);
  waitset_.attach(steps_);
  residuals_.resize(bank_.pair_count());
  for (std::size_t p = 0; p < bank_.pair_count(); ++p) {
    std::memset(&residuals_[p], 0, sizeof residuals_[p]);
    copy_text(residuals_[p].pair, bank_.pair_name(p));
  }
  alarms_.resize(bank_.pair_count());
  next_status_ = Clock::now();
  publish_status(vtol_msg_COMPONENT_RUNNING);
}

std::string DetectorNode::summary() const {
  const DetectorNodeCounters& c = counters_;
  char text[200];
  std::snprintf(text, sizeof text,
                "frames %ld accepted %ld rejected %ld (malformed %ld, non-finite %ld, stamp %ld) repeated %ld missed %ld "
                "alarms %ld decimated %ld",
                c.frames, c.accepted, c.rejected(), c.rejected_malformed, c.rejected_non_finite, c.rejected_stamp,
                c.repeated, c.missed_steps, c.alarms_raised, c.decimated);
  return text;
}

void DetectorNode::publish_status(vtol_msg_ComponentState state) {
  vtol_msg_ComponentStatus s;
  std::memset(&s, 0, sizeof s);
  bus::stamp(s, last_step_, last_stamp_ns_, options_.id);
  copy_text(s.component, options_.id);
  const bool degraded = counters_.rejected() > 0 || counters_.missed_steps > 0;
  s.state = (state == vtol_msg_COMPONENT_RUNNING && degraded) ? vtol_msg_COMPONENT_DEGRADED : state;
  s.rejected_samples = static_cast<std::uint64_t>(counters_.rejected());
  s.deadline_misses = frames_.status().deadline_missed_total;
  copy_text(s.message, summary());
  status_writer_.write(s);
  status_frames_ = counters_.frames;
  next_status_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.status_period_s));
}

void DetectorNode::acknowledge(std::uint64_t step) {
  if (ack_) ack_->ack(step);
}

void DetectorNode::reject(const char* reason, std::uint64_t step) {
  // Every rejection is visible at once in ComponentStatus; the log names the first few.
  if (counters_.rejected() <= 10) {
    log_.warn(std::string("rejected frame of step ") + std::to_string(step) + ": " + reason);
  }
  publish_status(vtol_msg_COMPONENT_RUNNING);
}

void DetectorNode::publish_outputs(const FrameResult& result, std::uint64_t step) {
  for (std::size_t p = 0; p < residuals_.size(); ++p) {
    const PairResidual& r = result.residuals[p];
    vtol_msg_PairResidual& m = residuals_[p];
    bus::stamp(m, step, result.stamp_ns, options_.id);
    m.prediction = r.prediction;
    m.measured = r.measured;
    m.error = r.error;
    m.z_score = r.statistic;     // the statistic the threshold is applied to
    m.stabilised = r.valid && r.stabilised;
    m.alarm = r.alarm;
    residual_writer_.write(m);
  }
  alarm_count_ = 0;
  for (const AlarmEvent& e : result.events) {
    vtol_msg_Alarm& a = alarms_[alarm_count_++];
    std::memset(&a, 0, sizeof a);
    bus::stamp(a, step, e.stamp_ns, options_.id);
    copy_text(a.pair, bank_.pair_name(e.pair));
    a.raised = e.raised;
    a.onset_stamp_ns = e.onset_stamp_ns;
    a.z_score = e.statistic;
    alarm_writer_.write(a);
    if (e.raised) ++counters_.alarms_raised;
    char text[160];
    std::snprintf(text, sizeof text, "alarm %s %s at stamp %" PRId64 " ns (onset %" PRId64 " ns, statistic %.2f)",
                  a.pair, e.raised ? "raised" : "cleared", e.stamp_ns, e.onset_stamp_ns, e.statistic);
    log_.info(text);
  }
}

void DetectorNode::resend_outputs() {
  for (const vtol_msg_PairResidual& m : residuals_) {
    if (m.header.step == last_step_ && m.header.stamp_ns == last_stamp_ns_) residual_writer_.write(m);
  }
  for (std::size_t i = 0; i < alarm_count_; ++i) alarm_writer_.write(alarms_[i]);
}

bool DetectorNode::skip_for_rate(std::int64_t stamp_ns) {
  if (options_.frame_period_ns <= 0 || !used_any_ || stamp_ns <= last_input_stamp_ns_) return false;
  // The input's frame spacing, averaged: only a source clearly faster than the configured
  // rate is thinned (jittered frames at about that rate, as in a flight log, are all used).
  const double spacing_ns = static_cast<double>(stamp_ns - last_input_stamp_ns_);
  input_spacing_ns_ = input_spacing_ns_ > 0.0 ? 0.9 * input_spacing_ns_ + 0.1 * spacing_ns : spacing_ns;
  last_input_stamp_ns_ = stamp_ns;
  const double period_ns = static_cast<double>(options_.frame_period_ns);
  if (input_spacing_ns_ > 0.6 * period_ns) return false;
  return static_cast<double>(stamp_ns - last_used_stamp_ns_) < period_ns - 0.5 * input_spacing_ns_;
}

void DetectorNode::handle_frame(const vtol_msg_SignalFrame& message) {
  ++counters_.frames;
  const std::uint64_t step = message.header.step;
  if (handled_any_ && step == last_step_ && message.header.stamp_ns == last_stamp_ns_) {
    ++counters_.repeated;
    resend_outputs();
    acknowledge(step);
    return;
  }
  if (handled_any_ && step > last_step_ + 1) counters_.missed_steps += static_cast<long>(step - last_step_ - 1);
  handled_any_ = true;
  last_step_ = step;
  last_stamp_ns_ = message.header.stamp_ns;
  alarm_count_ = 0;
  const FrameCheck check = from_message(message, frame_);
  if (check != FrameCheck::ok) {
    if (check == FrameCheck::non_finite) {
      ++counters_.rejected_non_finite;
    } else {
      ++counters_.rejected_malformed;
    }
    reject(frame_check_name(check), step);
    acknowledge(step);
    return;
  }
  if (skip_for_rate(message.header.stamp_ns)) {
    // Faster than the configured rate: the models are fitted per sample at that rate (ARX
    // orders, forgetting factor), so good frames between its ticks are acknowledged, not used.
    ++counters_.decimated;
    acknowledge(step);
    return;
  }
  const FrameResult& result = bank_.step(frame_);
  if (!result.accepted) {
    ++counters_.rejected_stamp;
    reject("stamp does not increase", step);
    acknowledge(step);
    return;
  }
  ++counters_.accepted;
  used_any_ = true;
  last_used_stamp_ns_ = message.header.stamp_ns;
  last_input_stamp_ns_ = message.header.stamp_ns;
  publish_outputs(result, step);
  acknowledge(step);
}

bool DetectorNode::spin_once(double timeout_s) {
  waitset_.wait(timeout_s);
  frames_.take_each([&](const vtol_msg_SignalFrame& m) { handle_frame(m); });
  steps_.take_each([&](const vtol_msg_SimStep& s) {
    if (s.final_step && !final_seen_) {
      final_seen_ = true;
      final_step_ = s.header.step;
      final_deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options_.final_grace_s));
    }
  });
  const auto now = Clock::now();
  if (counters_.frames != status_frames_ && now >= next_status_) publish_status(vtol_msg_COMPONENT_RUNNING);
  if (!final_seen_) return true;
  const bool final_handled = handled_any_ && last_step_ >= final_step_;
  return !(final_handled || now >= final_deadline_);
}

void DetectorNode::run() {
  while (!ShutdownSignal::requested() && spin_once(options_.status_period_s)) {
  }
  publish_status(vtol_msg_COMPONENT_STOPPING);
}

}  // namespace vtol::detection
