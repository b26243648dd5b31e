// The linearised formulation for Ipopt: constraints Bn x + sigma .* s = vn, a convex QP
// with constant Hessian and (within one solve) constant Jacobian, which the tuned options
// declare so Ipopt evaluates them once. The callbacks are the shared ones of
// AllocationTnlp; this formulation only supplies Bn and vn (ipopt_formulations.hpp).
#include "ipopt_formulations.hpp"

namespace vtol::allocation {

bool LinearAllocationTnlp::get_constraints_linearity(Ipopt::Index m, LinearityType* const_types) {
  for (int j = 0; j < m; ++j) const_types[j] = LINEAR;
  return true;
}

}  // namespace vtol::allocation
