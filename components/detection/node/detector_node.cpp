// Detector node: SignalFrame in, PairResidual and Alarm out, StepAck and ComponentStatus.
#include "detector_node.hpp"

#include <cinttypes>
#include <cstdio>
#include <cstring>

#include "vtol/common/signal_frame_message.hpp"

namespace vtol::detection {

namespace {
template <std::size_t N>
void copy_text(char (&dst)[N], const std::string& src) {
  std::snprintf(dst, N, "%s", src.c_str());
}
}  // namespace

DetectorNode::DetectorNode(bus::Participant& participant, const DetectorBankConfig& bank, bus::HostOptions options,
                           double frame_rate_hz)
    : host_(participant, std::move(options)),
      bank_(bank, frame_rate_hz),
      frames_(host_.trigger<vtol_msg_SignalFrame>("SignalFrame", [this](const vtol_msg_SignalFrame&) {
        ++counters_.frames;
        return true;
      })),
      residual_writer_(participant, "PairResidual"),
      alarm_writer_(participant, "Alarm") {
  const DetectorBank& pairs = bank_.bank();
  residuals_.resize(pairs.pair_count());
  for (std::size_t p = 0; p < pairs.pair_count(); ++p) {
    std::memset(&residuals_[p], 0, sizeof residuals_[p]);
    copy_text(residuals_[p].pair, pairs.pair_name(p));
  }
  alarms_.resize(pairs.pair_count());
}

std::string DetectorNode::summary() const {
  const DetectorNodeCounters& c = counters_;
  char text[200];
  std::snprintf(text, sizeof text,
                "frames %ld accepted %ld rejected %ld (malformed %ld, non-finite %ld, stamp %ld) repeated %llu missed %ld "
                "alarms %ld decimated %ld",
                c.frames, c.accepted, c.rejected(), c.rejected_malformed, c.rejected_non_finite, c.rejected_stamp,
                static_cast<unsigned long long>(host_.counters().repeated), c.missed_steps, c.alarms_raised, c.decimated);
  return text;
}

bus::ComponentHealth DetectorNode::health() const {
  bus::ComponentHealth h;
  h.degraded = counters_.rejected() > 0 || counters_.missed_steps > 0;
  h.rejected_samples = static_cast<std::uint64_t>(counters_.rejected());
  h.deadline_misses = frames_.status().deadline_missed_total;
  h.message = summary();
  return h;
}

void DetectorNode::reject(const char* reason, std::uint64_t step) {
  // Every rejection is visible at once in ComponentStatus; the log names the first few.
  if (counters_.rejected() <= 10) {
    host_.log().warn(std::string("rejected frame of step ") + std::to_string(step) + ": " + reason);
  }
  host_.publish_status_now();
}

void DetectorNode::publish_outputs(const FrameResult& result, std::uint64_t step) {
  const std::string& id = host_.options().id;
  for (std::size_t p = 0; p < residuals_.size(); ++p) {
    const PairResidual& r = result.residuals[p];
    vtol_msg_PairResidual& m = residuals_[p];
    bus::stamp(m, step, result.stamp_ns, id);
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
    bus::stamp(a, step, e.stamp_ns, id);
    copy_text(a.pair, bank_.bank().pair_name(e.pair));
    a.raised = e.raised;
    a.onset_stamp_ns = e.onset_stamp_ns;
    a.z_score = e.statistic;
    alarm_writer_.write(a);
    if (e.raised) ++counters_.alarms_raised;
    char text[160];
    std::snprintf(text, sizeof text, "alarm %s %s at stamp %" PRId64 " ns (onset %" PRId64 " ns, statistic %.2f)",
                  a.pair, e.raised ? "raised" : "cleared", e.stamp_ns, e.onset_stamp_ns, e.statistic);
    host_.log().info(text);
  }
}

void DetectorNode::resend(const bus::StepContext& ctx) {
  for (const vtol_msg_PairResidual& m : residuals_) {
    if (m.header.step == ctx.step && m.header.stamp_ns == last_stamp_ns_) residual_writer_.write(m);
  }
  for (std::size_t i = 0; i < alarm_count_; ++i) alarm_writer_.write(alarms_[i]);
}

std::uint64_t DetectorNode::next_consumed_step(const bus::StepContext& ctx) const {
  // Far enough for any rate a detector is fitted at (frames every 4 ms, a tick every 4 s).
  constexpr int kLookahead = 1000;
  if (regular_spacing_ns_ <= 0) return ctx.step + 1;
  return ctx.step + static_cast<std::uint64_t>(bank_.frames_until_use(ctx.stamp_ns, regular_spacing_ns_, kLookahead));
}

void DetectorNode::step(const bus::StepContext& ctx) {
  const vtol_msg_SignalFrame& message = *frames_.at(ctx.step);
  const std::uint64_t step = ctx.step;
  // One frame per step at the spacing of the two steps before: the clock the next use is
  // foreseen on. A gap or a change of spacing: every next frame is waited for until it holds.
  const std::int64_t spacing_ns = clock_any_ && step == last_step_ + 1 ? message.header.stamp_ns - last_stamp_ns_ : 0;
  regular_spacing_ns_ = spacing_ns > 0 && spacing_ns == clock_spacing_ns_ ? spacing_ns : 0;
  clock_spacing_ns_ = spacing_ns;
  clock_any_ = true;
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
    return;
  }
  switch (bank_.step(frame_)) {
    case FrameOutcome::kDecimated:  // between the configured rate's ticks: acknowledged, not used
      ++counters_.decimated;
      return;
    case FrameOutcome::kRejectedStamp:
      ++counters_.rejected_stamp;
      reject("stamp does not increase", step);
      return;
    case FrameOutcome::kStepped:
      ++counters_.accepted;
      publish_outputs(bank_.result(), step);
      return;
  }
}

}  // namespace vtol::detection
