#include "vtol/common/component_host.hpp"

#include <algorithm>
#include <cstdio>

#include "vtol/common/shutdown.hpp"
#include "vtol/common/waitset.hpp"

namespace vtol::bus {

std::set<std::string> with_host_value_flags(std::set<std::string> flags) {
  flags.insert({"id", "lockstep-id", "status-period", "final-grace"});
  return flags;
}

std::set<std::string> with_host_switch_flags(std::set<std::string> flags) {
  flags.insert({"no-lockstep", "acked-by-command"});
  return flags;
}

HostOptions host_options(const CommandLine& args, const std::string& default_id) {
  HostOptions o;
  o.id = args.get("id", default_id);
  o.lockstep_id = args.get("lockstep-id", o.id);
  o.lockstep = !args.has("no-lockstep");
  o.acked_by_command = args.has("acked-by-command");
  o.status_period_s = args.get_double("status-period", o.status_period_s);
  o.final_grace_s = args.get_double("final-grace", o.final_grace_s);
  if (o.id.empty()) throw UsageError("--id must not be empty");
  if (!(o.status_period_s > 0.0)) throw UsageError("--status-period must be > 0 s");
  if (!(o.final_grace_s >= 0.0)) throw UsageError("--final-grace must be >= 0 s");
  return o;
}

ComponentHost::ComponentHost(Participant& p, HostOptions options)
    : participant_(p),
      options_(std::move(options)),
      log_(options_.id),
      sim_end_(p, "SimEnd"),
      status_writer_(p, "ComponentStatus"),
      final_step_(options_.final_grace_s),
      trace_(options_.id) {
  if (options_.lockstep_id.empty()) options_.lockstep_id = options_.id;
}

ComponentHost::~ComponentHost() = default;

void ComponentHost::join(const HostInput& input, int offset, Await await) {
  if (offset != 0 && offset != -1) throw std::logic_error("a join takes step k or k-1");
  joins_.push_back({&input, offset, await});
}

bool ComponentHost::awaited_in_this_mode(const Join& j) const { return j.await == Await::kAlways || options_.lockstep; }

bool ComponentHost::complete(uint64_t step) {
  std::string waived;
  for (const Join& j : joins_) {
    if (!awaited_in_this_mode(j)) continue;
    const bool previous = j.offset == -1;
    if (previous && (!last_step_ || step != *last_step_ + 1)) continue;
    if (j.input->holds(step + static_cast<uint64_t>(static_cast<int64_t>(j.offset)))) continue;
    // The count now is read only for a missing sample; compute() reads it once a step.
    if (previous && j.input->writers_ever_matched() > j.writers_at_last_step) {
      waived += (waived.empty() ? "" : ", ") + j.input->endpoint().topic_name();
      continue;
    }
    return false;
  }
  if (!waived.empty()) {
    ++counters_.waived;
    log_.warn("step " + std::to_string(step) + ": not waiting for " + waived + " of step " + std::to_string(step - 1) +
              ": a writer joined since (a restarted partner), the one that owed it may be gone");
  }
  return true;
}

void ComponentHost::publish_status(int state) {
  if (component_ == nullptr) return;
  const ComponentHealth h = component_->health();
  vtol_msg_ComponentStatus s{};
  stamp(s, last_step_.value_or(0), last_stamp_ns_, options_.id);
  std::snprintf(s.component, sizeof s.component, "%s", options_.id.c_str());
  s.state = static_cast<vtol_msg_ComponentState>(state);
  if (state == vtol_msg_COMPONENT_RUNNING && h.degraded) s.state = vtol_msg_COMPONENT_DEGRADED;
  s.rejected_samples = h.rejected_samples;
  s.clamped_samples = h.clamped_samples;
  s.deadline_misses = h.deadline_misses;
  std::snprintf(s.message, sizeof s.message, "%s", h.message.c_str());
  status_writer_.write(s);
}

void ComponentHost::publish_status_now() { publish_status(vtol_msg_COMPONENT_RUNNING); }

void ComponentHost::compute(StepComponent& component, uint64_t step) {
  const StepContext ctx{step, trigger_->stamp_of(step)};
  // Delivery and wake-up are traced for the steps the plant waits for (all, for a component
  // acknowledged by the command): a detector's frames between its ticks wait, unwoken, for
  // the next one it uses.
  const bool awaited = options_.acked_by_command || !ack_due_ || step >= *ack_due_ || is_final(step);
  if (trace_.enabled() && awaited) {  // the written time is a lookup: not paid untraced
    trace_.mark_at(step, "written", trigger_->written_ns(step));  // by the trigger's writer
    trace_.mark_at(step, "wake", woke_ns_);
  }
  trace_.mark(step, "begin");
  component.step(ctx);
  trace_.mark(step, "end");
  for (Join& j : joins_) {  // one status read per awaited k-1 join, for complete()'s replaced-writer test
    if (j.offset == -1 && awaited_in_this_mode(j)) j.writers_at_last_step = j.input->writers_ever_matched();
  }
  ++counters_.steps;
  last_step_ = step;
  last_stamp_ns_ = ctx.stamp_ns;
  // A detector between its frame rate's ticks, or a component acknowledged by the command:
  // the plant waits for it next at `next_step_`. A prediction revised earlier is said at once.
  consumes_from_ = std::max(component.next_consumed_step(ctx), step + 1);
  next_step_ = options_.acked_by_command ? kNextStepFinal : consumes_from_;
  acknowledge(step, ack_due_ && next_step_ < *ack_due_);
  open_trigger();
  const double t_s = ctx.time_s();
  if (!last_status_time_s_ || t_s - *last_status_time_s_ >= options_.status_period_s - 1e-9) {
    last_status_time_s_ = t_s;
    publish_status(vtol_msg_COMPONENT_RUNNING);
  }
  // Keep k-1 for the next step's joins, and a few steps more: in realtime a reader pairs a
  // sample with the command the plant applied, a step or more before k-1 (command_in_force.hpp).
  for (auto& in : inputs_) in->forget_before(step > kInputStepsKept ? step - kInputStepsKept : 0);
  trigger_->forget_before(step + 1);
}

void ComponentHost::answer_repeats(StepComponent& component) {
  for (const uint64_t step : trigger_->take_arrived()) {
    if (!last_step_ || step != *last_step_) continue;
    // The plant re-sent the step answered last (it missed the answer): answer again.
    component.resend({step, last_stamp_ns_});
    ++counters_.repeated;
    // Answered again where the plant waits for it: where it was acknowledged, or the final step.
    if (last_acked_ == step || is_final(step)) acknowledge(step, true);
  }
}

void ComponentHost::open_trigger() {
  // In lockstep the plant releases a step only after this one's answers: frames before the
  // next consumed step wait, unwoken, for it (or for the final step, whichever comes first).
  if (!options_.lockstep || !last_step_) return;
  uint64_t from = consumes_from_;
  if (final_step_.seen()) from = std::min(from, final_step_.step());
  trigger_->open(from, *last_step_);
}

void ComponentHost::acknowledge(uint64_t step, bool always) {
  if (!ack_) return;
  if (!always && ack_due_ && step < *ack_due_ && !is_final(step)) return;
  ack_->ack(step, next_step_);
  ++counters_.acked;
  trace_.mark(step, "acked");
  last_acked_ = step;
  ack_due_ = next_step_;
}

void ComponentHost::advance(StepComponent& component) {
  for (;;) {
    const std::optional<uint64_t> step = trigger_->first_after(last_step_);
    if (!step) return;
    if (complete(*step)) {
      compute(component, *step);
      continue;
    }
    // A newer step held means the plant has moved on (paced on the wall clock; in lockstep
    // it releases one step at a time): this one is dropped rather than let the newer wait.
    if (!trigger_->holds_after(*step)) return;
    ++counters_.skipped;
    trigger_->forget_before(*step + 1);
  }
}

void ComponentHost::make_ack_when_heard() {
  // The plant starts step 0 once every acknowledging writer is matched; made only when this
  // component hears the writers of what step 0 needs, it cannot miss step 0.
  if (ack_ || !options_.lockstep || trigger_->input().matched_writers() == 0) return;
  for (const Join& j : joins_) {
    if (j.input->matched_writers() == 0) return;
  }
  ack_.emplace(participant_, options_.lockstep_id);
}

void ComponentHost::spin_once(StepComponent& component) {
  if (trace_.enabled()) woke_ns_ = StepTrace::now_ns();  // run() calls this as its waitset returns
  component_ = &component;
  make_ack_when_heard();
  // Side inputs and joins first: step k's partners are then in when its trigger is seen.
  for (auto& in : inputs_) in->drain();
  answer_repeats(component);
  advance(component);
  sim_end_.take_each([&](const vtol_msg_SimStep& s) {
    final_step_.note(s);
    open_trigger();
  });
  // The final step computed before it was announced: the plant waits for everyone there.
  if (last_step_ && is_final(*last_step_) && last_acked_ != last_step_) acknowledge(*last_step_, true);
}

bool ComponentHost::finished() const { return final_step_.done(last_step_.has_value(), last_step_.value_or(0)); }

int ComponentHost::run(StepComponent& component) {
  if (!trigger_) throw std::logic_error("component '" + options_.id + "' declared no trigger input");
  component_ = &component;
  WaitSet ws(participant_);
  for (const auto& in : inputs_) {
    if (&trigger_->input() == in.get()) {
      trigger_->attach_gated(ws);
    } else {
      ws.attach(in->endpoint());
    }
  }
  ws.attach(sim_end_);
  publish_status(vtol_msg_COMPONENT_STARTING);
  std::printf("ready\n");
  std::fflush(stdout);
  while (!ShutdownSignal::requested() && !finished()) {
    ws.wait(options_.poll_s);
    spin_once(component);
  }
  publish_status(vtol_msg_COMPONENT_STOPPING);
  const HostCounters& c = counters_;
  log_.info("stopped after " + (last_step_ ? "step " + std::to_string(*last_step_) : std::string("no step")) + ": " +
            std::to_string(c.steps) + " computed, " + std::to_string(c.repeated) + " answered again, " +
            std::to_string(c.skipped) + " skipped, " + std::to_string(c.waived) + " computed without a replaced writer's k-1 sample, " +
            std::to_string(c.acked) + " acknowledged");
  const int code = component.finish();
  component_ = nullptr;
  return code;
}

}  // namespace vtol::bus
