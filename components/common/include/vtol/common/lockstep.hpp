// The lockstep handshake (docs/ARCHITECTURE.md, "Time and lockstep").
//
// The plant is the clock. For control step k it writes its truth samples with
// header.step = k. Every component on the control path is data-triggered: it waits for its
// inputs of step k (each sample names its step), computes, writes its outputs with
// header.step = k, then acknowledges k on StepAck. In lockstep mode the plant integrates
// step k -> k+1 only after every expected component has acknowledged k, so a run is
// deterministic however slow the machine; in realtime mode it does not wait and the same
// components simply keep up. SimStep announces each step for observers (the recorder); SimEnd,
// the final step alone, is what every hosted component ends on.
//
// StepAcknowledger is the component side; LockstepBarrier the plant side.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "vtol/common/endpoint.hpp"
#include "vtol/common/step_trace.hpp"
#include "vtol/common/waitset.hpp"

namespace vtol::bus {

// Fills the common header of any sample.
template <typename T>
void stamp(T& sample, uint64_t step, int64_t stamp_ns, const std::string& source) {
  sample.header.step = step;
  sample.header.stamp_ns = stamp_ns;
  std::snprintf(sample.header.source, sizeof sample.header.source, "%s", source.c_str());
}

// A component stops after it has answered the final step, not on hearing of it: the
// SimEnd announcing the final step can arrive before that step's inputs do. If the final
// step's inputs never come (a component upstream died), it stops after a grace period.
class FinalStepWatch {
 public:
  explicit FinalStepWatch(double grace_s = 2.0) : grace_s_(grace_s) {}
  void note(const vtol_msg_SimStep& s) {
    if (!s.final_step || seen_) return;
    seen_ = true;
    step_ = s.header.step;
    seen_at_ = std::chrono::steady_clock::now();
  }
  bool done(bool answered_any, uint64_t last_answered_step) const {
    if (!seen_) return false;
    if (answered_any && last_answered_step >= step_) return true;
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - seen_at_).count() > grace_s_;
  }
  bool seen() const { return seen_; }
  uint64_t step() const { return step_; }  // the final step, once seen()

 private:
  double grace_s_;
  bool seen_ = false;
  uint64_t step_ = 0;
  std::chrono::steady_clock::time_point seen_at_{};
};

// What a StepAck's next_step says when the plant need not wait for the component again
// before the final step (its outputs reach the plant in what the plant consumes).
constexpr uint64_t kNextStepFinal = UINT64_MAX;

class StepAcknowledger {
 public:
  StepAcknowledger(Participant& p, std::string component);
  // Done with `step`; the plant waits for this component next at `next_step` (<= step: at
  // step + 1; kNextStepFinal: at the final step only).
  void ack(uint64_t step, uint64_t next_step = 0);
  const std::string& component() const { return component_; }

 private:
  std::string component_;
  Writer<vtol_msg_StepAck> writer_;
  vtol_msg_StepAck sample_{};
};

// A component is waited for at the steps it asked for: every step, unless its last StepAck
// named a later next_step (a detector between the ticks of its frame rate; a component whose
// outputs reach the plant in the ActuatorCommand it waits for anyway); every component at
// the final step. Until its first StepAck, at every step.
// Observers (the per-pair detectors) are waited for like every other component while their
// StepAck writer lives; one whose writer is gone (its process ended, or died and its lease
// expired) is dropped for the rest of the run, so a lost observer cannot stall the loop
// (one that dies before its first acknowledgement is not known by its writer, and waited for).
// The control path has no such escape: without its allocator the run stops.
class LockstepBarrier {
 public:
  LockstepBarrier(Participant& p, std::vector<std::string> expected_components,
                  std::vector<std::string> observers = {});

  // Blocks until every expected component due at `step` (every one at a final step) has
  // acknowledged it, or the timeout passes. Returns the components still missing (empty on
  // success). Acks for other steps are kept.
  std::vector<std::string> wait_all(uint64_t step, double timeout_s, bool final_step = false);
  // Blocks until a StepAck writer of every expected component is matched (discovery done).
  bool wait_discovered(double timeout_s);
  // Everyone waited for now: the components, and the observers not dropped.
  const std::vector<std::string>& expected() const { return expected_; }
  // Observers dropped since the last call, for the caller's log.
  std::vector<std::string> take_dropped();
  // Marks `ack:<component>` in `trace` when each StepAck is taken (nullptr: not traced).
  void trace_acks(StepTrace* trace) { trace_ = trace; }

 private:
  void drain();
  void drop_lost_observers();
  std::vector<std::string> expected_;
  std::set<std::string> observers_;
  std::map<std::string, dds_instance_handle_t> writer_of_;  // from each component's acks
  std::vector<std::string> dropped_;
  Reader<vtol_msg_StepAck> reader_;
  WaitSet waitset_;
  std::map<uint64_t, std::set<std::string>> acks_;
  struct Excused {
    uint64_t after = 0;   // its newest acknowledged step
    uint64_t until = 0;   // the next step it asked to be waited for at: not waited for between
  };
  std::map<std::string, Excused> excused_;
  StepTrace* trace_ = nullptr;
  std::map<std::string, const char*> ack_event_;  // component -> its interned trace event
};

}  // namespace vtol::bus
