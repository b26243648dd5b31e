// Minimum-norm solution y of M y = r through a fixed-size SVD (no allocation), shared by
// the pseudo-inverse and least-norm baselines. Singular values below a relative threshold
// (axes no actuator reaches, such as side force in hover) get no inverse.
#pragma once

#include <Eigen/SVD>

#include "vtol/allocation/allocation_problem.hpp"

namespace vtol::allocation {

class MinimumNormSolve {
 public:
  ActuatorVector operator()(const NormalisedMatrix& m, const Wrench& r) {
    svd_.compute(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const auto& s = svd_.singularValues();
    const double threshold = kRelativeThreshold * s[0];
    const Wrench rhs = svd_.matrixU().transpose() * r;
    ActuatorVector y = ActuatorVector::Zero();
    for (int k = 0; k < s.size(); ++k) y[k] = s[k] > threshold ? rhs[k] / s[k] : 0.0;
    return svd_.matrixV() * y;
  }

 private:
  static constexpr double kRelativeThreshold = 1e-9;  // of the largest singular value
  Eigen::JacobiSVD<NormalisedMatrix> svd_;
};

}  // namespace vtol::allocation
