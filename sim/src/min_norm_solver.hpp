// A small equality-constrained trim solver: find x with f(x) = 0 closest to a reference,
//   min sum(((x - x_ref) / scale)^2)  s.t.  f(x) = 0,  lower <= x <= upper,
// by Gauss-Newton steps on the minimum-norm solution of the linearised constraints
// (complete orthogonal decomposition, so redundant or always-zero equations are fine) and
// an active set for the bounds: a variable that ends outside its range is fixed at the
// bound and the rest solved again.
//
// For trim computations only (dynamic sizes, numerical Jacobian): not for per-step use.
#pragma once

#include <Eigen/Core>
#include <functional>

namespace vtol::sim::detail {

using TrimFunction = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

struct MinNormProblem {
  TrimFunction residual;
  Eigen::VectorXd reference;
  Eigen::VectorXd scale;
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  double tolerance = 1e-8;   // converged when |f(x)| is below this
  int max_iterations = 100;
};

struct MinNormSolution {
  Eigen::VectorXd x;
  double residual_norm = 0.0;
  bool converged = false;
};

MinNormSolution solve_min_norm(const MinNormProblem& problem);

}  // namespace vtol::sim::detail
