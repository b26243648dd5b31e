// Dense symmetric indefinite LDL^T factorisation (Bunch-Kaufman pivoting) for the small KKT
// systems of the allocation problem, and its registration as Ipopt's MA27 linear solver.
//
// Ipopt factorises its KKT matrix (here about 24 x 24) at every iteration. MUMPS spends most
// of that time on per-call bookkeeping (PLATFORM_NOTES); a dense factorisation of a matrix
// this small is a few microseconds. Ipopt 3.11's HSL loader accepts any routines with the
// Fortran interface of MA27 (analyse ma27ad, factorise ma27bd, solve ma27cd, defaults
// ma27id); use_dense_ldl_as_ma27() hands it ours in-process (LSL_setMA27), after which
// `linear_solver ma27` runs this code. It reports the inertia Ipopt needs (number of negative
// eigenvalues) and rank deficiency as MA27 does. It is not a sparse solver: memory and time
// grow as n^2 and n^3, fine up to a few hundred unknowns. It does skip the update of a
// column that the pivot does not couple to: the linearised QP's Hessian block is diagonal,
// so eliminating its 18 variables only updates the 6 x 6 constraint block (a pivot column
// that is exactly zero there changes nothing, so the factors are the same).
#pragma once

namespace vtol::allocation {

struct LdlFactorResult {
  int negative_eigenvalues = 0;
  int rank = 0;
};

// In-place factorisation P A P' = L D L' of the n x n symmetric matrix `a` (column-major,
// both triangles filled). On return the strict lower triangle holds L (unit diagonal
// implied) except the first subdiagonal entry of each 2x2 pivot, which with the diagonal
// holds D. `perm` (n) receives P, `block` (n) the pivot sizes (1, or 2 then 0), `work` needs
// 2n doubles. Pivots with max(|a_kk|, column) <= zero_pivot count as zero (rank deficiency).
LdlFactorResult ldl_factor(double* a, int n, int* perm, int* block, double* work, double zero_pivot);

// Solves A x = b in place with the factors of ldl_factor; `work` needs n doubles. Zero
// pivots contribute zero (a least-squares-like answer on the singular part).
void ldl_solve(const double* a, int n, const int* perm, const int* block, double* rhs, double* work);

// Registers the dense LDL^T as Ipopt's MA27 (idempotent, thread-safe). After this an
// IpoptApplication with linear_solver = ma27 uses it.
void use_dense_ldl_as_ma27();

// The MA27 Fortran interface over the dense factorisation (what Ipopt calls).
extern "C" {
void vtol_ma27id(int* icntl, double* cntl);
void vtol_ma27ad(int* n, int* nz, const int* irn, const int* icn, int* iw, int* liw, int* ikeep, int* iw1, int* nsteps,
                 int* iflag, int* icntl, double* cntl, int* info, double* ops);
void vtol_ma27bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw, int* liw, int* ikeep,
                 int* nsteps, int* maxfrt, int* iw1, int* icntl, double* cntl, int* info);
void vtol_ma27cd(int* n, double* a, int* la, int* iw, int* liw, double* w, int* maxfrt, double* rhs, int* iw1,
                 int* nsteps, int* icntl, double* cntl);
}

}  // namespace vtol::allocation
