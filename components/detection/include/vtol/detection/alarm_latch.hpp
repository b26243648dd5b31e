// Persistence logic shared by every channel's monitor: an alarm is raised after
// `persistence_samples` consecutive samples beyond the threshold and cleared after as many
// consecutive samples within it; the onset is the stamp of the first sample of the raising
// run. It knows nothing about what "beyond" means: the caller decides per sample.
#pragma once

#include <cstdint>

namespace vtol::detection {

struct LatchStep {
  bool alarm = false;                // state after this sample
  bool raised = false;               // went on at this sample
  bool cleared = false;              // went off at this sample
  std::int64_t onset_stamp_ns = 0;   // first sample of the run that raised the alarm
};

class AlarmLatch {
 public:
  explicit AlarmLatch(int persistence_samples = 1) : persistence_(persistence_samples < 1 ? 1 : persistence_samples) {}

  LatchStep step(std::int64_t stamp_ns, bool beyond) {
    LatchStep out;
    if (!alarm_) {
      if (beyond) {
        if (run_ == 0) run_start_ns_ = stamp_ns;
        if (++run_ >= persistence_) {
          alarm_ = true;
          out.raised = true;
          onset_ns_ = run_start_ns_;
          run_ = 0;
        }
      } else {
        run_ = 0;
      }
    } else {
      run_ = beyond ? 0 : run_ + 1;
      if (run_ >= persistence_) {
        alarm_ = false;
        out.cleared = true;
        run_ = 0;
      }
    }
    out.alarm = alarm_;
    out.onset_stamp_ns = onset_ns_;
    return out;
  }
  bool alarm() const { return alarm_; }

 private:
  int persistence_;
  int run_ = 0;          // consecutive samples beyond (or within, while alarmed)
  bool alarm_ = false;
  std::int64_t run_start_ns_ = 0;
  std::int64_t onset_ns_ = 0;
};

}  // namespace vtol::detection
