// ARX model fitted online by recursive least squares:
//   y(t) = sum_{i=1..na} a_i y(t-i) + sum_inputs sum_{j=0..nb-1} b_j u(t-d-j) [+ c] + e(t)
// (Keipour et al., ICRA 2019, Eq. 1, with several inputs and an optional bias c).
//
// Order of operations per sample (the point of the model): the prediction of y(t) is made
// from y(t-1..t-na) and the inputs up to u(t-d), *then* the error against y(t) is formed,
// *then* the parameters are updated with it. y(t) never enters its own regressor. An input
// with delay 0 contributes u(t), which is known before y(t) (a command precedes its effect).
//
// Besides the one-step prediction the model can report an H-step output-error prediction:
// y(t) simulated from the measured outputs up to t-H with the parameters held at t-H and the
// measured inputs since then, so a fault that the one-step model would absorb within a few
// samples still shows as an error growing over the horizon. It does not resample: lags are
// in samples of whatever rate it is fed.
#pragma once

#include <vector>

#include "vtol/detection/recursive_least_squares.hpp"
#include "vtol/detection/sample_history.hpp"

namespace vtol::detection {

struct ArxInputSpec {
  int nb = 1;      // number of input taps
  int delay = 0;   // d >= 0, in samples
};

struct ArxSpec {
  int na = 1;                          // autoregressive order (0 allowed: FIR)
  std::vector<ArxInputSpec> inputs;    // one entry per exogenous input
  bool bias = false;
  int horizon_samples = 1;             // 1: one-step prediction error; H > 1: output error over H
};

struct ArxStep {
  double prediction = 0.0;          // monitored prediction of y(t) (one-step or H-step)
  double one_step_prediction = 0.0; // the RLS prediction used for the update
  double error = 0.0;               // y(t) - prediction
  bool predicted = false;           // enough history for the monitored prediction
};

class ArxModel {
 public:
  // Throws std::invalid_argument on orders that do not fit kMaxRegressors.
  ArxModel(const ArxSpec& spec, const RlsConfig& rls);

  int regressor_size() const { return size_; }
  int input_count() const { return static_cast<int>(spec_.inputs.size()); }

  // One sample: `inputs` holds u_k(t) for every input k (size input_count()). With `learn`
  // false the model predicts and keeps its lag history but leaves its parameters untouched
  // (a sample from outside the regime the model describes).
  ArxStep step(double y, const double* inputs, bool learn = true);

  const RecursiveLeastSquares& estimator() const { return rls_; }
  const ArxSpec& spec() const { return spec_; }
  long samples() const { return samples_; }

 private:
  // Regressor for time t-`back` built from measured outputs (back = 0: now).
  void build_regressor(int back, RegressorVector& phi) const;
  double simulate_horizon() const;

  ArxSpec spec_;
  int size_;
  int history_depth_;     // samples of lag needed by the one-step regressor
  RecursiveLeastSquares rls_;
  SampleHistory outputs_;               // y(t-1), y(t-2), ... (ago(0) = y(t-1) during step)
  std::vector<SampleHistory> inputs_;   // u_k(t), u_k(t-1), ...
  std::vector<RegressorVector> theta_history_;  // parameters after each of the last H updates
  std::size_t theta_head_ = 0;
  mutable std::vector<double> simulated_;       // scratch for the horizon simulation
  RegressorVector phi_;
  long samples_ = 0;
};

}  // namespace vtol::detection
