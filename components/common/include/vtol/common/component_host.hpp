// The component host: the lockstep machinery every DDS node shares, written once
// (docs/ARCHITECTURE.md, "The component host").
//
// A component declares the input that names its steps (the trigger: SensorData for the
// controller, VehicleState for sensing, ...), the inputs joined to it (the sample of the
// same step k, or of k-1) and its side inputs (every sample, in arrival order: fault
// reports, alarms). The host owns the rest, the same in realtime and lockstep mode:
//   - joining: step k is computed once its trigger and every awaited join are held;
//   - a repeated step (the plant re-sent it) is answered again, not computed twice;
//   - the StepAck, made once the writers of the trigger and of every awaited join are
//     matched (a plant that waits for the ack writer before step 0 is then heard), written
//     at the steps the plant waits for it at: each names the next (next_consumed_step:
//     a detector's frame rate's next tick; with acked_by_command the final step, the
//     ActuatorCommand acknowledging the rest), and the final step;
//   - waking for the trigger only from the next consumed step on (StepGate);
//   - the final-step watch on SimEnd, ComponentStatus (at the first step, then every
//     status_period_s of simulation time, and STOPPING at the end), the `ready` line and
//     shutdown on SIGTERM.
// Nothing stalls on a slow partner: once a newer trigger is held (the plant has moved on,
// which in lockstep it does not), a step still missing a join is skipped (counted).
#pragma once

#include <cstdint>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "vtol/common/cli.hpp"
#include "vtol/common/endpoint.hpp"
#include "vtol/common/lockstep.hpp"
#include "vtol/common/log.hpp"
#include "vtol/common/step_gate.hpp"
#include "vtol/common/step_trace.hpp"

namespace vtol::bus {

struct HostOptions {
  std::string id;                 // log prefix, header.source, ComponentStatus.component
  std::string lockstep_id;        // the name steps are acknowledged under; empty: id
  bool lockstep = true;           // acknowledge steps; await lockstep-only joins
  double status_period_s = 1.0;   // ComponentStatus period, simulation time (sample stamps)
  double final_grace_s = 2.0;     // stop this long after the final step is announced, answered or not
  double poll_s = 0.5;            // wake-up period for shutdown and the final-step grace
  // The component's step k ends before the ActuatorCommand k the plant waits for anyway
  // (sensing, controller, allocator: the command is made of their outputs), so that command
  // is its acknowledgement: it acknowledges the first step it computes (and each re-sent
  // one of those) and the final step, no other (`--acked-by-command`).
  bool acked_by_command = false;
};

// The flags every node takes, the same everywhere: --id NAME, --lockstep-id NAME,
// --status-period S, --final-grace S (values), --no-lockstep and --acked-by-command (switches).
std::set<std::string> with_host_value_flags(std::set<std::string> flags);
std::set<std::string> with_host_switch_flags(std::set<std::string> flags);
// Reads them from a CommandLine built with the lists above; UsageError on a bad value.
HostOptions host_options(const CommandLine& args, const std::string& default_id);

// What a component says about itself in ComponentStatus.
struct ComponentHealth {
  uint64_t rejected_samples = 0;
  uint64_t clamped_samples = 0;
  uint64_t deadline_misses = 0;
  bool degraded = false;          // reported as DEGRADED while running
  std::string message;
};

// When a joined input is awaited.
enum class Await {
  kAlways,
  kLockstepOnly,  // in realtime the component uses whatever it holds
};

struct StepContext {
  uint64_t step = 0;
  int64_t stamp_ns = 0;           // the trigger's stamp: simulation time of the step
  double time_s() const { return static_cast<double>(stamp_ns) * 1e-9; }
};

// The component side: compute a step, answer it again, describe itself.
class StepComponent {
 public:
  virtual ~StepComponent() = default;
  // Computes ctx.step from the host's inputs and writes its outputs.
  virtual void step(const StepContext& ctx) = 0;
  // The plant re-sent the step last computed: write its outputs again (no recompute).
  virtual void resend(const StepContext& ctx) = 0;
  // After step(ctx): the first later step whose trigger this component may use (a detector
  // fitted at a lower rate than its frames come: its frame rate's next tick). The plant
  // waits for it next at that step; the steps between are computed and not acknowledged, so
  // it must never be later than a step whose outputs anyone needs by the step after it. The
  // host is not woken for the triggers between (taken with the next one), so the trigger's
  // history must hold them (SignalFrame keeps 64).
  virtual uint64_t next_consumed_step(const StepContext& ctx) const { return ctx.step + 1; }
  virtual ComponentHealth health() const = 0;
  // After the loop ends: log what the run did; the process's exit code.
  virtual int finish() { return 0; }
};

// One subscribed topic, untyped, as the host's loop sees it.
class HostInput {
 public:
  virtual ~HostInput() = default;
  virtual void drain() = 0;
  virtual const Endpoint& endpoint() const = 0;
  virtual bool holds(uint64_t step) const = 0;
  virtual void forget_before(uint64_t step) = 0;
  uint32_t matched_writers() const { return reader_status(endpoint().handle()).matched_writers; }
  uint32_t writers_ever_matched() const { return bus::writers_ever_matched(endpoint().handle()); }
};

// How many steps back of each input the host holds (k-1 for the joins, older for the
// command a realtime plant applied late: command_in_force.hpp); 32 ms at 250 Hz.
constexpr uint64_t kInputStepsKept = 8;

// A topic whose samples are held by step (a re-sent step replaces its sample),
// kInputStepsKept steps back, for the component to read in step(). An optional callback
// sees every sample as it arrives, before any step is computed from it, and may refuse it
// (returns false): a refused sample is not held (the component counts why).
template <typename T>
class StepInput final : public HostInput {
 public:
  // `profile`: a QoS profile of config/qos.yaml other than the topic's for this reader.
  StepInput(Participant& p, const std::string& topic, std::function<bool(const T&)> on_sample, const std::string& profile = "")
      : reader_(p, topic, profile), on_sample_(std::move(on_sample)) {}

  // The sample of exactly this step, if held.
  const T* at(uint64_t step) const {
    const auto it = held_.find(step);
    return it == held_.end() ? nullptr : &it->second.sample;
  }
  // The newest held sample, if any.
  const T* newest() const { return held_.empty() ? nullptr : &held_.rbegin()->second.sample; }
  // The newest held sample of a step <= `step`, if any.
  const T* newest_up_to(uint64_t step) const {
    auto it = held_.upper_bound(step);
    return it == held_.begin() ? nullptr : &std::prev(it)->second.sample;
  }
  ReaderStatus status() const { return reader_.status(); }

  void drain() override {
    reader_.take_each([&](const T& s, const dds_sample_info_t& info) {
      if (on_sample_ && !on_sample_(s)) return;
      held_[s.header.step] = {s, info.source_timestamp};
      arrived_.push_back(s.header.step);
    });
  }
  const Endpoint& endpoint() const override { return reader_; }
  bool holds(uint64_t step) const override { return held_.count(step) > 0; }
  // Keeps the newest sample however old: newest() still has it when its writer fell silent.
  void forget_before(uint64_t step) override {
    if (held_.empty()) return;
    auto until = held_.lower_bound(step);
    if (until == held_.end()) until = std::prev(until);
    held_.erase(held_.begin(), until);
  }

  // Host side: steps that arrived since the last call, and the held steps in order.
  std::vector<uint64_t> take_arrived() {
    std::vector<uint64_t> a;
    a.swap(arrived_);
    return a;
  }
  std::optional<uint64_t> first_after(std::optional<uint64_t> step) const {
    const auto it = step ? held_.upper_bound(*step) : held_.begin();
    return it == held_.end() ? std::nullopt : std::optional<uint64_t>(it->first);
  }
  bool holds_after(uint64_t step) const { return held_.upper_bound(step) != held_.end(); }
  int64_t stamp_of(uint64_t step) const { return held_.at(step).sample.header.stamp_ns; }
  // When its writer wrote the held sample of `step` (DDS source timestamp, CLOCK_REALTIME).
  int64_t written_ns(uint64_t step) const { return held_.at(step).source_timestamp_ns; }

 private:
  struct Held {
    T sample;
    int64_t source_timestamp_ns;
  };
  Reader<T> reader_;
  std::function<bool(const T&)> on_sample_;
  std::map<uint64_t, Held> held_;
  std::vector<uint64_t> arrived_;
};

// A topic whose every sample goes to a callback, in arrival order, before the step inputs
// are looked at (fault reports, alarms, allocation feedback).
template <typename T>
class EventInput final : public HostInput {
 public:
  EventInput(Participant& p, const std::string& topic, std::function<void(const T&)> fn) : reader_(p, topic), fn_(std::move(fn)) {}
  void drain() override { reader_.take_each([&](const T& s) { fn_(s); }); }
  const Endpoint& endpoint() const override { return reader_; }
  bool holds(uint64_t) const override { return false; }
  void forget_before(uint64_t) override {}

 private:
  Reader<T> reader_;
  std::function<void(const T&)> fn_;
};

// Samples of an event topic (fault reports, alarms) held until the step after their own: a
// sample of step j counts from the first step computed after j, in every run alike, whatever
// the moment it arrived within step j.
template <typename T>
class HeldEvents {
 public:
  void hold(const T& sample) { held_.push_back(sample); }
  // Gives every held sample of a step before `step` to `fn`, in arrival order; keeps the rest.
  template <typename Fn>
  void apply_before(uint64_t step, Fn&& fn) {
    auto kept = held_.begin();
    for (auto it = held_.begin(); it != held_.end(); ++it) {
      if (it->header.step < step) {
        fn(*it);
      } else {
        *kept++ = *it;
      }
    }
    held_.erase(kept, held_.end());
  }

 private:
  std::vector<T> held_;
};

struct HostCounters {
  uint64_t steps = 0;        // computed
  uint64_t repeated = 0;     // answered again
  uint64_t skipped = 0;      // dropped, a join missing, once a newer step was held
  uint64_t waived = 0;       // computed without a k-1 join whose writer was replaced
  uint64_t acked = 0;        // StepAcks written (re-sent steps' included)
};

class ComponentHost {
 public:
  ComponentHost(Participant& p, HostOptions options);
  ~ComponentHost();
  ComponentHost(const ComponentHost&) = delete;
  ComponentHost& operator=(const ComponentHost&) = delete;

  // The input that names the steps. Exactly one per component.
  template <typename T>
  StepInput<T>& trigger(const std::string& topic, std::function<bool(const T&)> on_sample = {}) {
    auto& in = add(std::make_unique<StepInput<T>>(participant_, topic, std::move(on_sample)));
    trigger_ = std::make_unique<TriggerView<T>>(in);
    return in;
  }
  // An input read by step; join() says which of its steps each computed step awaits.
  // `profile` overrides the topic's QoS profile for this reader: "command_every" for an
  // ActuatorCommand join, whose keep-last-1 reader would let a second writer's sample (a
  // rogue's, a restarted allocator's) overwrite the step's command before it is taken.
  template <typename T>
  StepInput<T>& input(const std::string& topic, std::function<bool(const T&)> on_sample = {}, const std::string& profile = "") {
    return add(std::make_unique<StepInput<T>>(participant_, topic, std::move(on_sample), profile));
  }
  // Step k awaits `input`'s sample of step k + offset (offset 0 or -1). A k-1 join is not
  // awaited for the first step computed or after a gap (its partner was never asked for), nor
  // once a writer has joined the input since step k-1 was computed: a restarted partner's
  // predecessor may have died between its outputs of k-1, after the plant had what it waits
  // for, and the new one computes k only after this component does.
  void join(const HostInput& input, int offset, Await await);
  template <typename T>
  void events(const std::string& topic, std::function<void(const T&)> fn) {
    add(std::make_unique<EventInput<T>>(participant_, topic, std::move(fn)));
  }

  // Runs until the final step is answered (or its grace passes) or shutdown is requested.
  int run(StepComponent& component);

  // Publishes ComponentStatus now (for example at once after a rejection).
  void publish_status_now();

  bool lockstep() const { return options_.lockstep; }
  const HostOptions& options() const { return options_; }
  const Log& log() const { return log_; }
  const HostCounters& counters() const { return counters_; }

  // One pass of the loop without waiting (tests drive the host with it).
  void spin_once(StepComponent& component);
  bool finished() const;

 private:
  struct Join {
    const HostInput* input;
    int offset;
    Await await;
    uint32_t writers_at_last_step = 0;  // k-1 joins: writers_ever_matched() when the last step was computed
  };
  // The trigger, typed access kept behind an interface.
  class Trigger {
   public:
    virtual ~Trigger() = default;
    virtual std::vector<uint64_t> take_arrived() = 0;
    virtual std::optional<uint64_t> first_after(std::optional<uint64_t> step) const = 0;
    virtual bool holds_after(uint64_t step) const = 0;
    virtual int64_t stamp_of(uint64_t step) const = 0;
    virtual int64_t written_ns(uint64_t step) const = 0;
    virtual const HostInput& input() const = 0;
    virtual void forget_before(uint64_t step) = 0;
    // Attaches the trigger to `ws`, waking only as open() says where a gate is free.
    virtual void attach_gated(WaitSet& ws) = 0;
    virtual void open(uint64_t from, uint64_t again) = 0;
  };
  template <typename T>
  class TriggerView final : public Trigger {
   public:
    explicit TriggerView(StepInput<T>& in) : in_(in) {}
    std::vector<uint64_t> take_arrived() override { return in_.take_arrived(); }
    std::optional<uint64_t> first_after(std::optional<uint64_t> step) const override { return in_.first_after(step); }
    bool holds_after(uint64_t step) const override { return in_.holds_after(step); }
    int64_t stamp_of(uint64_t step) const override { return in_.stamp_of(step); }
    int64_t written_ns(uint64_t step) const override { return in_.written_ns(step); }
    const HostInput& input() const override { return in_; }
    void forget_before(uint64_t step) override { in_.forget_before(step); }
    void attach_gated(WaitSet& ws) override {
      gate_ = std::make_unique<StepGate<T>>();
      if (gate_->available()) {
        ws.attach(in_.endpoint(), gate_->filter());
      } else {
        ws.attach(in_.endpoint());
      }
    }
    void open(uint64_t from, uint64_t again) override {
      if (gate_ && gate_->available()) gate_->open(from, again);
    }

   private:
    StepInput<T>& in_;
    std::unique_ptr<StepGate<T>> gate_;
  };

  template <typename In>
  In& add(std::unique_ptr<In> in) {
    In& ref = *in;
    inputs_.push_back(std::move(in));
    return ref;
  }
  bool awaited_in_this_mode(const Join& j) const;  // kLockstepOnly joins: in lockstep only
  bool complete(uint64_t step);
  void compute(StepComponent& component, uint64_t step);
  void advance(StepComponent& component);
  void answer_repeats(StepComponent& component);
  void make_ack_when_heard();
  void open_trigger();
  // Acknowledges `step` if the plant waits for this component there (or `always`).
  void acknowledge(uint64_t step, bool always);
  bool is_final(uint64_t step) const { return final_step_.seen() && step == final_step_.step(); }
  void publish_status(int state);

  Participant& participant_;
  HostOptions options_;
  Log log_;
  std::vector<std::unique_ptr<HostInput>> inputs_;
  std::unique_ptr<Trigger> trigger_;
  std::vector<Join> joins_;
  Reader<vtol_msg_SimStep> sim_end_;     // SimEnd: the final step, once (not every SimStep: no wake-up per step)
  Writer<vtol_msg_ComponentStatus> status_writer_;
  std::optional<StepAcknowledger> ack_;
  FinalStepWatch final_step_;
  StepTrace trace_;                      // $VTOL_STEP_TRACE: written, wake, begin, end, acked per step
  int64_t woke_ns_ = 0;                  // when the last pass of the loop began (traced runs only)
  StepComponent* component_ = nullptr;   // while run() or spin_once() is on the stack
  std::optional<uint64_t> last_step_;
  std::optional<uint64_t> ack_due_;      // the next step the plant waits for us at (none: every step)
  std::optional<uint64_t> last_acked_;
  uint64_t next_step_ = 0;               // what the last computed step said of the next one
  uint64_t consumes_from_ = 0;           // the component's next consumed step (the trigger's gate)
  int64_t last_stamp_ns_ = 0;
  std::optional<double> last_status_time_s_;
  HostCounters counters_;
};

}  // namespace vtol::bus
