// Z-score monitor of a prediction error: running mean and variance, a stabilisation gate,
// a threshold with persistence, and the statistic compared with it.
//
//   z(t) = (e(t) - mean_e(t-1)) / max(sigma_e(t-1), min_sigma)  (scored before e(t) is learnt)
//   m(t) = mean of e over the last `window_samples` samples
//   s(t) = (m(t) - mean_m(t-1)) / max(sigma_m(t-1), min_sigma)  (window 1: s = z, the classic)
// The windowed statistic is scored against its own running distribution, so a threshold
// means the same number of standard deviations whatever the window and the error's
// autocorrelation; a persistent bias of a fraction of the noise shows within a window.
// An alarm is raised when s is beyond `threshold` (in the configured direction) for
// `persistence_samples` consecutive samples after the gate has opened, and cleared after
// as many consecutive samples within it.
//
// Means and variances are exponentially weighted with memory `scale_samples` (cumulative
// Welford statistics until that many samples were seen, and throughout when 0). With
// `clip_sigma` > 0 the error is clipped to mean +- clip_sigma * sigma before it updates the
// statistics (a robust scale: a fault or a spike cannot inflate sigma by much); errors while
// an alarm is raised update nothing when `freeze_when_alarmed` is set.
// It knows nothing about what the error means or what rate it comes at.
#pragma once

#include <cstdint>

#include "vtol/detection/alarm_latch.hpp"
#include "vtol/detection/sample_history.hpp"

namespace vtol::detection {

enum class AlarmDirection { both, above, below };

struct ZScoreConfig {
  int stabilisation_samples = 0;   // no alarm before this many scored samples
  double threshold = 3.0;          // on |s| (or s, -s for one-sided)
  int persistence_samples = 1;     // consecutive samples beyond the threshold to raise
  int window_samples = 1;          // samples averaged into the statistic
  int scale_samples = 0;           // memory of mean/variance; 0 = whole history
  double clip_sigma = 0.0;         // robust update bound; 0 = none
  double min_sigma = 1e-9;         // floor on sigma, in the unit of the error
  AlarmDirection direction = AlarmDirection::both;
  bool freeze_when_alarmed = false;
  // One-sided only: after the statistic went beyond the threshold on the side the fault
  // cannot produce, no alarm for this many samples. An error of the impossible sign (more
  // thrust than the model predicts) says the model does not hold in this manoeuvre, so an
  // error of the other sign just after it is no evidence of a fault either.
  int contradiction_hold_samples = 0;
};

struct ZScoreStep {
  double z = 0.0;            // single-sample score
  double statistic = 0.0;    // windowed score compared with the threshold
  bool stabilised = false;   // gate open
  bool beyond = false;       // statistic beyond the threshold this sample
  bool alarm = false;        // alarm state after this sample
  bool raised = false;       // alarm went on at this sample
  bool cleared = false;      // alarm went off at this sample
  std::int64_t onset_stamp_ns = 0;  // first sample of the run that raised the alarm
};

class ZScoreMonitor {
 public:
  explicit ZScoreMonitor(const ZScoreConfig& config);

  // One error sample at `stamp_ns`; a non-finite error is rejected (counted) and changes
  // nothing.
  ZScoreStep step(std::int64_t stamp_ns, double error);

  // Forgets the samples of the current window (not the running statistics): after a gap in
  // the error series the window mean must not join errors from before and after it.
  void restart_window();

  double mean() const { return error_.mean; }
  double sigma() const { return error_.sigma(config_.min_sigma); }
  long samples() const { return samples_; }
  long rejected() const { return rejected_; }
  bool alarm() const { return latch_.alarm(); }
  const ZScoreConfig& config() const { return config_; }

 private:
  // Running mean and variance of one series (raw error or its window mean).
  struct RunningMoments {
    double mean = 0.0;
    double variance = 0.0;
    double sigma(double floor) const;
    void learn(double value, long samples, const ZScoreConfig& config);
  };
  bool beyond(double statistic) const;
  bool contradicts(double statistic) const;

  ZScoreConfig config_;
  RunningMoments error_;
  RunningMoments windowed_;
  long samples_ = 0;
  long rejected_ = 0;
  SampleHistory window_;
  double window_sum_ = 0.0;
  long window_pushes_ = 0;
  long since_contradiction_ = -1;   // samples since the last contradiction; -1: none yet
  AlarmLatch latch_;
};

}  // namespace vtol::detection
