// Recursive least squares with exponential forgetting, for one linear-in-parameters model
// y(t) = phi(t)' theta + e(t).
//
// Update (Ljung, System Identification, Eq. 11.63 with forgetting factor lambda):
//   e     = y - phi' theta                (a-priori error, returned)
//   k     = P phi / (lambda + phi' P phi)
//   theta = theta + k e
//   P     = (P - k phi' P) / lambda
// Numerical safety over hours of data:
//   - P is updated as a symmetric rank-1 downdate on one triangle and mirrored, so it stays
//     exactly symmetric;
//   - under poor excitation forgetting inflates P by 1/lambda per sample (covariance
//     windup); the trace of P is bounded by `max_covariance_trace` by uniform rescaling,
//     which is the regularisation of this estimator;
//   - a non-positive or non-finite denominator or diagonal resets P to `initial_covariance`
//     times identity (theta is kept) and is counted in resets().
// Non-finite samples are rejected and counted, never folded into theta.
// Sizes are chosen at run time up to kMaxRegressors; storage is inline (no heap).
#pragma once

#include <Eigen/Core>

namespace vtol::detection {

constexpr int kMaxRegressors = 24;

using RegressorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRegressors, 1>;
using RegressorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxRegressors, kMaxRegressors>;

struct RlsConfig {
  double forgetting = 0.995;            // lambda in (0, 1]; memory ~ 1/(1 - lambda) samples
  double initial_covariance = 1e3;      // P(0) = initial_covariance * I
  double max_covariance_trace = 1e6;    // bound on trace(P): anti-windup under poor excitation
};

class RecursiveLeastSquares {
 public:
  // `size` regressors (1..kMaxRegressors). Throws std::invalid_argument on a bad size or
  // configuration (the config loader checks ranges first and names the field).
  RecursiveLeastSquares(int size, const RlsConfig& config);

  int size() const { return size_; }
  double predict(const RegressorVector& phi) const { return phi.dot(theta_); }

  // One update with y(t) and its regressor; returns the a-priori error y - phi' theta.
  // A non-finite phi or y is rejected (theta and P unchanged) and NaN is returned.
  double update(const RegressorVector& phi, double y);

  // Back to theta = 0 (or the given theta) and P = P(0).
  void reset();
  void reset(const RegressorVector& theta);

  const RegressorVector& parameters() const { return theta_; }
  const RegressorMatrix& covariance() const { return covariance_; }
  long updates() const { return updates_; }
  long resets() const { return resets_; }      // covariance resets for numerical reasons
  long rejected() const { return rejected_; }  // non-finite samples refused

 private:
  void reset_covariance();

  int size_;
  RlsConfig config_;
  RegressorVector theta_;
  RegressorMatrix covariance_;
  RegressorVector p_phi_;  // scratch, kept to avoid re-deriving sizes per call
  long updates_ = 0;
  long resets_ = 0;
  long rejected_ = 0;
};

}  // namespace vtol::detection
