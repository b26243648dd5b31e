#include "min_norm_solver.hpp"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <vector>

namespace vtol::sim::detail {

namespace {

// Gauss-Newton on the free variables with the others held where they are.
MinNormSolution solve_free(const MinNormProblem& p, Eigen::VectorXd x, const std::vector<bool>& free) {
  const int n = static_cast<int>(x.size());
  std::vector<int> index;
  for (int i = 0; i < n; ++i) {
    if (free[i]) index.push_back(i);
  }
  const int m_free = static_cast<int>(index.size());
  MinNormSolution s;
  Eigen::VectorXd r = p.residual(x);
  for (int iteration = 0; iteration < p.max_iterations; ++iteration) {
    // Scaled coordinates z = (x - x_ref) / scale; Jacobian by central differences.
    Eigen::MatrixXd jacobian(r.size(), m_free);
    Eigen::VectorXd z(m_free);
    for (int k = 0; k < m_free; ++k) {
      const int i = index[k];
      const double h = 1e-6 * p.scale[i];
      Eigen::VectorXd plus = x, minus = x;
      plus[i] += h;
      minus[i] -= h;
      jacobian.col(k) = (p.residual(plus) - p.residual(minus)) / (2.0 * h) * p.scale[i];
      z[k] = (x[i] - p.reference[i]) / p.scale[i];
    }
    // Minimum-norm z_new with J (z_new - z) = -r.
    const Eigen::VectorXd z_new = jacobian.completeOrthogonalDecomposition().solve(jacobian * z - r);
    const Eigen::VectorXd dz = z_new - z;
    // Halve the step while it makes the residual worse (far from the solution only).
    double step = 1.0;
    Eigen::VectorXd x_try = x;
    Eigen::VectorXd r_try;
    for (int halving = 0; halving < 30; ++halving) {
      x_try = x;
      for (int k = 0; k < m_free; ++k) x_try[index[k]] += step * dz[k] * p.scale[index[k]];
      r_try = p.residual(x_try);
      if (r_try.norm() <= std::max(r.norm(), 1e-3 * p.tolerance)) break;
      step *= 0.5;
    }
    x = x_try;
    r = r_try;
    if (dz.norm() * step < 1e-12) break;
  }
  s.x = x;
  s.residual_norm = r.norm();
  s.converged = s.residual_norm < p.tolerance;
  return s;
}

}  // namespace

MinNormSolution solve_min_norm(const MinNormProblem& p) {
  const int n = static_cast<int>(p.reference.size());
  std::vector<bool> free(n, true);
  Eigen::VectorXd x = p.reference.cwiseMax(p.lower).cwiseMin(p.upper);
  MinNormSolution s;
  for (int round = 0; round <= n; ++round) {
    s = solve_free(p, x, free);
    // Fix the variable furthest outside its range (in scaled units), then solve again.
    int worst = -1;
    double worst_violation = 1e-12;
    for (int i = 0; i < n; ++i) {
      if (!free[i]) continue;
      const double violation = std::max(p.lower[i] - s.x[i], s.x[i] - p.upper[i]) / p.scale[i];
      if (violation > worst_violation) {
        worst_violation = violation;
        worst = i;
      }
    }
    if (worst < 0) return s;
    free[worst] = false;
    x = s.x.cwiseMax(p.lower).cwiseMin(p.upper);
  }
  s.converged = false;
  return s;
}

}  // namespace vtol::sim::detail
