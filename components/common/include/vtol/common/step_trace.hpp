// Step trace: where a lockstep step's time goes across processes (docs/BENCHMARKS.md,
// "Where a lockstep step goes"). When $VTOL_STEP_TRACE names a directory, each process of
// the handshake records the time of every event of every step (the plant: publish, each
// StepAck's arrival, release, physics; a hosted component: when its trigger sample was
// written, by that sample's DDS source timestamp, its wake-up, step begin and end, ack
// written) and writes them when it ends to DIR/<process>.csv as `step,event,t_ns`;
// tools/step_trace.py turns the files into a per-hop breakdown. The clock is
// CLOCK_REALTIME, the clock of Cyclone's source timestamps, shared by every process of one
// host; across hosts the times compare only as well as the hosts' clocks agree.
//
// Off (one branch per event) when the variable is unset. Nothing reads a time back into the
// run: a traced lockstep run computes and records what an untraced one does.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace vtol::bus {

class StepTrace {
 public:
  // `process` names the file; the directory comes from $VTOL_STEP_TRACE (unset: off).
  explicit StepTrace(std::string process);
  ~StepTrace();  // writes the file
  StepTrace(const StepTrace&) = delete;
  StepTrace& operator=(const StepTrace&) = delete;

  bool enabled() const { return !directory_.empty(); }
  // `event` must outlive the trace (a literal, or a name from intern()).
  void mark(uint64_t step, const char* event) {
    if (enabled()) mark_at(step, event, now_ns());
  }
  void mark_at(uint64_t step, const char* event, int64_t t_ns) {
    if (enabled()) events_.push_back({step, event, t_ns});
  }
  // A stable copy of a name made at run time (the barrier's `ack:<component>`).
  const char* intern(const std::string& name) { return names_.insert(name).first->c_str(); }
  static int64_t now_ns();

 private:
  struct Event {
    uint64_t step;
    const char* event;
    int64_t t_ns;
  };
  std::string process_;
  std::string directory_;
  std::vector<Event> events_;
  std::set<std::string> names_;
};

}  // namespace vtol::bus
