// When the wrench residual changed: a slow exponential mean of the residual (the model's
// own, slowly varying mismatch: airframe aerodynamics the estimate gets wrong, rotor
// inflow), used `baseline_delay_s` late so a fault's onset is not yet in it; the change is
// the residual minus that baseline, weighted per axis (force_scale_n, moment_scale_nm).
// The trigger fires when the weighted norm of the change stays above trigger_threshold
// for trigger_persistence_s; it then freezes the baseline (the fit measures the change
// against it) until re-armed. It arms only after the baseline has warmed up (one time
// constant plus the delay) from a start or a restart; resume() re-arms at once from the
// latest residual (after a fit that found no fault: in gusts a warm-up after every dropped
// fit left the identifier deaf for 2.2 s in every 3, and a lock falling into that gap was
// named late, against a baseline that had absorbed it, with the wrong sign).
#pragma once

#include <array>

#include "vtol/identification/identification_config.hpp"
#include "vtol/identification/identification_types.hpp"

namespace vtol::identification {

class ResidualTrigger {
 public:
  static constexpr int kMaxDelaySteps = 256;

  // A delay longer than kMaxDelaySteps steps is a ConfigError naming residual.baseline_delay_s.
  ResidualTrigger(const ResidualConfig& config, const std::string& source_file, double dt_s);

  // One residual; true on the step the trigger fires.
  bool update(const Wrench& residual);
  bool fired() const { return fired_; }
  // Warmed up and not fired: fire_now() may freeze the baseline.
  bool armed() const { return !fired_ && seen_ >= warmup_steps_; }
  // Fire on other evidence (a detector's alarm), as if the change had stayed above the threshold.
  void fire_now() { fired_ = true; }
  // residual - frozen (or current delayed) baseline.
  Wrench change(const Wrench& residual) const { return residual - baseline_used_; }
  const Wrench& baseline() const { return baseline_used_; }
  // Weighted norm of the latest change.
  double change_norm() const { return change_norm_; }
  // Forget everything: the next residual starts a new baseline (warm-up again).
  void restart();
  // Armed again at once, the baseline restarted at the latest residual (the change the
  // last fit judged no fault is the new normal).
  void resume();
  const Eigen::Matrix<double, 6, 1>& weights() const { return weights_; }

 private:
  Eigen::Matrix<double, 6, 1> weights_;  // 1 / scale^2 per axis
  double alpha_ = 0.0;
  double threshold_ = 0.0;
  int delay_steps_ = 0;
  int persistence_steps_ = 1;
  int warmup_steps_ = 0;
  int seen_ = 0;
  int above_ = 0;
  int head_ = 0;
  bool fired_ = false;
  double change_norm_ = 0.0;
  Wrench baseline_ = Wrench::Zero();
  Wrench baseline_used_ = Wrench::Zero();
  Wrench latest_ = Wrench::Zero();
  std::array<Wrench, kMaxDelaySteps + 1> delayed_{};
};

}  // namespace vtol::identification
