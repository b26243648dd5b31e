// The MA27 Fortran interface (as Ipopt 3.11's HSL loader declares it) over the dense
// Bunch-Kaufman LDL^T of dense_ldl.cpp, and its registration with Ipopt.
//
// Storage: MA27 gives the caller arrays A (LA doubles, the NZ matrix values first) and IW
// (LIW ints) that must carry the factors from ma27bd to ma27cd. The dense factor lives in
// A after the NZ input values, followed by 2N doubles of workspace; IW holds N, NZ, the
// permutation and the pivot block sizes. Indices are 1-based (Fortran) and may name either
// triangle; duplicates add up, as in MA27. INFO entries Ipopt reads: 1 (flag), 2 (error or
// rank), 5/6 (recommended LA/LIW), 12/13 (compressions, always 0), 15 (negative eigenvalues).
#include <coin/HSLLoader.h>

#include <algorithm>
#include <mutex>

#include "vtol/allocation/dense_ldl.hpp"

namespace vtol::allocation {

namespace {

constexpr int kHeader = 2;  // IW[0] = N, IW[1] = NZ

long required_la(int n, int nz) { return static_cast<long>(nz) + static_cast<long>(n) * n + 2L * n; }
int required_liw(int n) { return kHeader + 2 * n; }

void clear_info(int* info) { std::fill(info, info + 20, 0); }

}  // namespace

extern "C" {

void vtol_ma27id(int* icntl, double* cntl) {
  std::fill(icntl, icntl + 30, 0);
  std::fill(cntl, cntl + 5, 0.0);
  icntl[0] = 6;   // error stream (unused: this implementation prints nothing)
  icntl[1] = 6;   // warning stream
  cntl[0] = 0.1;  // MA27's pivot tolerance; Bunch-Kaufman chooses its own (stable) pivots
  cntl[2] = 0.0;  // a pivot column at most this large counts as zero
}

void vtol_ma27ad(int* n, int* nz, const int* irn, const int* icn, int* /*iw*/, int* /*liw*/, int* ikeep, int* /*iw1*/,
                 int* nsteps, int* /*iflag*/, int* /*icntl*/, double* /*cntl*/, int* info, double* ops) {
  clear_info(info);
  if (*n < 1 || *nz < 0) {
    info[0] = -1;  // MA27: N out of range (or NZ negative: -2)
    if (*nz < 0) info[0] = -2;
    return;
  }
  for (int e = 0; e < *nz; ++e) {
    if (irn[e] < 1 || irn[e] > *n || icn[e] < 1 || icn[e] > *n) {
      info[0] = 1;  // MA27's warning for out-of-range indices; Ipopt treats it as fatal
      info[1] = e + 1;
      return;
    }
  }
  std::fill(ikeep, ikeep + 3 * *n, 0);
  *nsteps = 1;
  info[4] = static_cast<int>(required_la(*n, *nz));
  info[5] = required_liw(*n);
  *ops = static_cast<double>(*n) * *n * *n / 3.0;
}

void vtol_ma27bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw, int* liw, int* /*ikeep*/,
                 int* /*nsteps*/, int* maxfrt, int* /*iw1*/, int* /*icntl*/, double* cntl, int* info) {
  clear_info(info);
  const int dim = *n, count = *nz;
  if (*liw < required_liw(dim)) {
    info[0] = -3;
    info[1] = required_liw(dim);
    return;
  }
  if (*la < required_la(dim, count)) {
    info[0] = -4;
    info[1] = static_cast<int>(required_la(dim, count));
    return;
  }
  double* dense = a + count;
  double* work = dense + static_cast<long>(dim) * dim;
  std::fill(dense, dense + static_cast<long>(dim) * dim, 0.0);
  for (int e = 0; e < count; ++e) {
    const int i = irn[e] - 1, j = icn[e] - 1;
    dense[i + static_cast<long>(j) * dim] += a[e];
    if (i != j) dense[j + static_cast<long>(i) * dim] += a[e];
  }
  iw[0] = dim;
  iw[1] = count;
  int* perm = iw + kHeader;
  int* block = perm + dim;
  const LdlFactorResult r = ldl_factor(dense, dim, perm, block, work, cntl[2]);
  *maxfrt = dim;
  info[8] = dim * dim;
  info[9] = required_liw(dim);
  info[14] = r.negative_eigenvalues;
  if (r.rank < dim) {
    info[0] = 3;  // MA27: matrix rank deficient, INFO(2) = rank
    info[1] = r.rank;
  }
}

void vtol_ma27cd(int* n, double* a, int* /*la*/, int* iw, int* /*liw*/, double* w, int* /*maxfrt*/, double* rhs,
                 int* /*iw1*/, int* /*nsteps*/, int* /*icntl*/, double* /*cntl*/) {
  const int dim = *n, count = iw[1];
  const int* perm = iw + kHeader;
  ldl_solve(a + count, dim, perm, perm + dim, rhs, w);
}

}  // extern "C"

void use_dense_ldl_as_ma27() {
  static std::once_flag once;
  std::call_once(once, [] { LSL_setMA27(vtol_ma27ad, vtol_ma27bd, vtol_ma27cd, vtol_ma27id); });
}

}  // namespace vtol::allocation
