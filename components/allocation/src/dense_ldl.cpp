// Bunch-Kaufman LDL^T of a dense symmetric matrix (Golub & Van Loan, Matrix Computations,
// 4th ed., Sec. 4.4.4; the pivot choice of LAPACK dsytf2). See dense_ldl.hpp.
#include <cmath>
#include <utility>

#include "vtol/allocation/dense_ldl.hpp"

namespace vtol::allocation {

namespace {

// Column-major access.
inline double& at(double* a, int n, int i, int j) { return a[i + static_cast<long>(j) * n]; }
inline double at(const double* a, int n, int i, int j) { return a[i + static_cast<long>(j) * n]; }

// Symmetric interchange of rows/columns p < q of the active block (from k on), and of the
// rows of L computed so far, keeping M = (P A P') as the invariant.
void interchange(double* a, int n, int k, int p, int q, int* perm) {
  for (int j = 0; j < k; ++j) std::swap(at(a, n, p, j), at(a, n, q, j));
  for (int j = k; j < n; ++j) std::swap(at(a, n, p, j), at(a, n, q, j));
  for (int i = k; i < n; ++i) std::swap(at(a, n, i, p), at(a, n, i, q));
  std::swap(perm[p], perm[q]);
}

}  // namespace

LdlFactorResult ldl_factor(double* a, int n, int* perm, int* block, double* work, double zero_pivot) {
  const double alpha = (1.0 + std::sqrt(17.0)) / 8.0;  // balances growth of 1x1 and 2x2 steps
  LdlFactorResult result;
  for (int i = 0; i < n; ++i) perm[i] = i;
  int k = 0;
  while (k < n) {
    const double absakk = std::abs(at(a, n, k, k));
    int imax = k;
    double colmax = 0.0;
    for (int i = k + 1; i < n; ++i) {
      if (std::abs(at(a, n, i, k)) > colmax) {
        colmax = std::abs(at(a, n, i, k));
        imax = i;
      }
    }
    if (!(std::max(absakk, colmax) > zero_pivot)) {
      // Zero column: a zero pivot. Leave it out (D = 0, L column 0) and count the deficiency.
      for (int i = k; i < n; ++i) at(a, n, i, k) = 0.0;
      block[k] = 1;
      ++k;
      continue;
    }
    int kp = k, step = 1;
    if (absakk < alpha * colmax) {
      double rowmax = 0.0;
      for (int j = k; j < n; ++j) {
        if (j != imax) rowmax = std::max(rowmax, std::abs(at(a, n, imax, j)));
      }
      if (absakk * rowmax >= alpha * colmax * colmax) {
        kp = k;
      } else if (std::abs(at(a, n, imax, imax)) >= alpha * rowmax) {
        kp = imax;
      } else {
        kp = imax;
        step = 2;
      }
    }
    const int kk = k + step - 1;
    if (kp != kk) interchange(a, n, k, kk, kp, perm);

    if (step == 1) {
      const double d = at(a, n, k, k);
      for (int i = k + 1; i < n; ++i) work[i] = at(a, n, i, k) / d;
      for (int j = k + 1; j < n; ++j) {
        const double ajk = at(a, n, j, k);
        if (ajk == 0.0) continue;  // an uncoupled column is left as it is (see the header)
        for (int i = j; i < n; ++i) {
          at(a, n, i, j) -= work[i] * ajk;
          at(a, n, j, i) = at(a, n, i, j);
        }
      }
      for (int i = k + 1; i < n; ++i) at(a, n, i, k) = work[i];
      if (d < 0.0) ++result.negative_eigenvalues;
      ++result.rank;
      block[k] = 1;
    } else {
      const double d11 = at(a, n, k, k), d21 = at(a, n, k + 1, k), d22 = at(a, n, k + 1, k + 1);
      const double det = d11 * d22 - d21 * d21;  // < 0 by the pivot choice: one eigenvalue of each sign
      double* l1 = work;
      double* l2 = work + n;
      for (int i = k + 2; i < n; ++i) {
        const double a1 = at(a, n, i, k), a2 = at(a, n, i, k + 1);
        l1[i] = (a1 * d22 - a2 * d21) / det;
        l2[i] = (a2 * d11 - a1 * d21) / det;
      }
      for (int j = k + 2; j < n; ++j) {
        const double a1 = at(a, n, j, k), a2 = at(a, n, j, k + 1);
        if (a1 == 0.0 && a2 == 0.0) continue;
        for (int i = j; i < n; ++i) {
          at(a, n, i, j) -= l1[i] * a1 + l2[i] * a2;
          at(a, n, j, i) = at(a, n, i, j);
        }
      }
      for (int i = k + 2; i < n; ++i) {
        at(a, n, i, k) = l1[i];
        at(a, n, i, k + 1) = l2[i];
      }
      result.negative_eigenvalues += det < 0.0 ? 1 : (d11 + d22 < 0.0 ? 2 : 0);
      result.rank += 2;
      block[k] = 2;
      block[k + 1] = 0;
    }
    k += step;
  }
  return result;
}

void ldl_solve(const double* a, int n, const int* perm, const int* block, double* rhs, double* work) {
  // y = P b, then L z = y, D w = z, L' t = w, x = P' t.
  for (int i = 0; i < n; ++i) work[i] = rhs[perm[i]];
  for (int k = 0; k < n; ++k) {
    // Column k of L; a 2x2 pivot's first subdiagonal entry is D, not L.
    const int first = block[k] == 2 ? k + 2 : k + 1;
    for (int i = first; i < n; ++i) work[i] -= at(a, n, i, k) * work[k];
  }
  for (int k = 0; k < n;) {
    if (block[k] == 2) {
      const double d11 = at(a, n, k, k), d21 = at(a, n, k + 1, k), d22 = at(a, n, k + 1, k + 1);
      const double det = d11 * d22 - d21 * d21;
      const double z1 = work[k], z2 = work[k + 1];
      work[k] = (d22 * z1 - d21 * z2) / det;
      work[k + 1] = (d11 * z2 - d21 * z1) / det;
      k += 2;
    } else {
      const double d = at(a, n, k, k);
      work[k] = d != 0.0 ? work[k] / d : 0.0;
      k += 1;
    }
  }
  for (int k = n - 1; k >= 0; --k) {
    // Row k of L' uses column k of L; skip the D entry of a 2x2 pivot.
    const int first = block[k] == 2 ? k + 2 : k + 1;
    double sum = work[k];
    for (int i = first; i < n; ++i) sum -= at(a, n, i, k) * work[i];
    work[k] = sum;
  }
  for (int i = 0; i < n; ++i) rhs[perm[i]] = work[i];
}

}  // namespace vtol::allocation
