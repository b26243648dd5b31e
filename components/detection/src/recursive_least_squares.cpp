// Recursive least squares with forgetting; see the header for the equations and the
// safeguards (symmetric downdate, trace bound, reset on numerical breakdown).
#include "vtol/detection/recursive_least_squares.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vtol::detection {

RecursiveLeastSquares::RecursiveLeastSquares(int size, const RlsConfig& config)
    : size_(size), config_(config) {
  if (size < 1 || size > kMaxRegressors) {
    throw std::invalid_argument("RLS size " + std::to_string(size) + " outside 1.." +
                                std::to_string(kMaxRegressors));
  }
  if (!(config.forgetting > 0.0 && config.forgetting <= 1.0)) {
    throw std::invalid_argument("RLS forgetting factor must be in (0, 1]");
  }
  if (!(config.initial_covariance > 0.0) || !(config.max_covariance_trace >= config.initial_covariance * size)) {
    throw std::invalid_argument("RLS covariance: need initial > 0 and max trace >= initial * size");
  }
  theta_ = RegressorVector::Zero(size_);
  p_phi_ = RegressorVector::Zero(size_);
  reset_covariance();
}

void RecursiveLeastSquares::reset_covariance() {
  covariance_ = RegressorMatrix::Identity(size_, size_) * config_.initial_covariance;
}

void RecursiveLeastSquares::reset() {
  theta_.setZero();
  reset_covariance();
}

void RecursiveLeastSquares::reset(const RegressorVector& theta) {
  theta_ = theta;
  reset_covariance();
}

double RecursiveLeastSquares::update(const RegressorVector& phi, double y) {
  if (!std::isfinite(y) || !phi.allFinite()) {
    ++rejected_;
    return std::nan("");
  }
  const double error = y - phi.dot(theta_);
  const double lambda = config_.forgetting;
  p_phi_.noalias() = covariance_ * phi;  // P is symmetric, so this is also (phi' P)'
  const double denominator = lambda + phi.dot(p_phi_);
  if (!(denominator > 0.0) || !std::isfinite(denominator)) {
    ++resets_;
    reset_covariance();
    return error;
  }
  const double inv_denominator = 1.0 / denominator;
  theta_.noalias() += p_phi_ * (error * inv_denominator);

  // P <- (P - P phi phi' P / denominator) / lambda on the upper triangle, mirrored.
  const double inv_lambda = 1.0 / lambda;
  double trace = 0.0;
  bool healthy = true;
  for (int j = 0; j < size_; ++j) {
    const double pj = p_phi_(j) * inv_denominator;
    for (int i = 0; i <= j; ++i) {
      const double value = (covariance_(i, j) - p_phi_(i) * pj) * inv_lambda;
      covariance_(i, j) = value;
      covariance_(j, i) = value;
    }
    const double diagonal = covariance_(j, j);
    healthy = healthy && diagonal > 0.0 && std::isfinite(diagonal);
    trace += diagonal;
  }
  if (!healthy) {
    ++resets_;
    reset_covariance();
  } else if (trace > config_.max_covariance_trace) {
    covariance_ *= config_.max_covariance_trace / trace;
  }
  ++updates_;
  return error;
}

}  // namespace vtol::detection
