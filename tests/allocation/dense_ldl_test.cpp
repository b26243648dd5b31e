// The dense Bunch-Kaufman LDL^T and its MA27 interface: solutions, inertia (what Ipopt's
// inertia correction relies on), rank deficiency, and Ipopt giving the same allocation
// with it as with MUMPS.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>
#include <vector>

#include "test_support.hpp"
#include "vtol/allocation/dense_ldl.hpp"

namespace vtol::allocation {
namespace {

using Matrix = Eigen::MatrixXd;

struct Factors {
  Matrix a;
  std::vector<int> perm, block;
  LdlFactorResult result;
};

Factors factor(const Matrix& m) {
  Factors f{m, std::vector<int>(m.rows()), std::vector<int>(m.rows()), {}};
  std::vector<double> work(2 * m.rows());
  f.result = ldl_factor(f.a.data(), static_cast<int>(m.rows()), f.perm.data(), f.block.data(), work.data(), 0.0);
  return f;
}

Eigen::VectorXd solve(const Factors& f, const Eigen::VectorXd& b) {
  Eigen::VectorXd x = b;
  std::vector<double> work(b.size());
  ldl_solve(f.a.data(), static_cast<int>(b.size()), f.perm.data(), f.block.data(), x.data(), work.data());
  return x;
}

int negative_eigenvalues(const Matrix& m) {
  const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Matrix>(m).eigenvalues();
  return static_cast<int>((ev.array() < 0.0).count());
}

// A KKT matrix as Ipopt assembles it: [H + Sigma, J'; J, -delta I].
Matrix kkt_matrix(std::mt19937& rng, int n, int m, double delta) {
  std::normal_distribution<double> normal;
  Matrix k = Matrix::Zero(n + m, n + m);
  for (int i = 0; i < n; ++i) k(i, i) = 0.1 + std::abs(normal(rng));
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) k(n + j, i) = k(i, n + j) = normal(rng);
    k(n + j, n + j) = -delta;
  }
  return k;
}

TEST(DenseLdl, SolvesRandomSymmetricIndefiniteSystemsAndCountsNegativeEigenvalues) {
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + trial % 29;  // a zero 1x1 matrix would be singular
    Matrix m = Matrix::NullaryExpr(n, n, [&] { return normal(rng); });
    m = (m + m.transpose()).eval();
    if (trial % 3 == 0) m.diagonal().setZero();  // forces 2x2 pivots
    const Factors f = factor(m);
    const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&] { return normal(rng); });
    const Eigen::VectorXd x = solve(f, b);
    EXPECT_EQ(f.result.rank, n) << "trial " << trial;
    EXPECT_EQ(f.result.negative_eigenvalues, negative_eigenvalues(m)) << "trial " << trial;
    EXPECT_LT((m * x - b).norm(), 1e-9 * (m.norm() * x.norm() + b.norm())) << "trial " << trial;
  }
}

TEST(DenseLdl, KktMatricesHaveTheInertiaOfTheirConstraintCount) {
  // With H positive definite, [H J'; J -delta I] has exactly m negative eigenvalues: the
  // inertia Ipopt checks before accepting a step.
  std::mt19937 rng(9);
  for (int trial = 0; trial < 100; ++trial) {
    const Matrix k = kkt_matrix(rng, 18, 6, trial % 2 ? 0.0 : 1e-8);
    const Factors f = factor(k);
    EXPECT_EQ(f.result.negative_eigenvalues, 6);
    const Eigen::VectorXd b = Eigen::VectorXd::Ones(24);
    EXPECT_LT((k * solve(f, b) - b).norm(), 1e-9 * k.norm() * 24);
  }
}

TEST(DenseLdl, ReportsRankDeficiency) {
  Matrix m = Matrix::Zero(4, 4);
  m(0, 0) = 2.0;
  m(1, 2) = m(2, 1) = 1.0;  // a 2x2 block of rank 2; row/column 3 is zero
  const Factors f = factor(m);
  EXPECT_EQ(f.result.rank, 3);
}

TEST(DenseLdl, Ma27InterfaceSumsDuplicatesFromEitherTriangle) {
  std::mt19937 rng(2);
  const Matrix k = kkt_matrix(rng, 6, 2, 1e-6);
  const int n = 8;
  // Triplets as Ipopt may hand them over: some in the upper triangle, a diagonal split in two.
  std::vector<int> irn, jcn;
  std::vector<double> values;
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      if (k(i, j) == 0.0) continue;
      if (i == j) {
        irn.insert(irn.end(), {i + 1, i + 1});
        jcn.insert(jcn.end(), {j + 1, j + 1});
        values.insert(values.end(), {0.25 * k(i, j), 0.75 * k(i, j)});
      } else {
        const bool upper = (i + j) % 2 == 0;
        irn.push_back(upper ? j + 1 : i + 1);
        jcn.push_back(upper ? i + 1 : j + 1);
        values.push_back(k(i, j));
      }
    }
  }
  int nn = n, nz = static_cast<int>(values.size());
  int icntl[30], info[20], nsteps = 0, iflag = 0, maxfrt = 0;
  double cntl[5], ops = 0.0;
  vtol_ma27id(icntl, cntl);
  std::vector<int> ikeep(3 * n), iw1(2 * n);
  vtol_ma27ad(&nn, &nz, irn.data(), jcn.data(), nullptr, nullptr, ikeep.data(), iw1.data(), &nsteps, &iflag, icntl,
              cntl, info, &ops);
  ASSERT_EQ(info[0], 0);
  int la = info[4], liw = info[5];
  std::vector<double> a(la);
  std::copy(values.begin(), values.end(), a.begin());
  std::vector<int> iw(liw);
  vtol_ma27bd(&nn, &nz, irn.data(), jcn.data(), a.data(), &la, iw.data(), &liw, ikeep.data(), &nsteps, &maxfrt,
              iw1.data(), icntl, cntl, info);
  ASSERT_EQ(info[0], 0);
  EXPECT_EQ(info[14], 2);  // two constraints: two negative eigenvalues
  Eigen::VectorXd rhs = Eigen::VectorXd::LinSpaced(n, -1.0, 1.0), b = rhs;
  std::vector<double> w(maxfrt);
  vtol_ma27cd(&nn, a.data(), &la, iw.data(), &liw, w.data(), &maxfrt, rhs.data(), iw1.data(), &nsteps, icntl, cntl);
  EXPECT_LT((k * rhs - b).norm(), 1e-10);

  int small = 4;
  vtol_ma27bd(&nn, &nz, irn.data(), jcn.data(), a.data(), &small, iw.data(), &liw, ikeep.data(), &nsteps, &maxfrt,
              iw1.data(), icntl, cntl, info);
  EXPECT_EQ(info[0], -4) << "a too small real workspace is reported as MA27 does";
}

TEST(DenseLdl, IpoptGivesTheSameAllocationWithItAsWithMumps) {
  using namespace testing;
  AllocationConfig dense = test_config(), mumps = test_config();
  dense.ipopt.linear_solver = "dense_ldl";
  mumps.ipopt.linear_solver = "mumps";
  dense.ipopt.tol = mumps.ipopt.tol = 1e-10;
  ScriptedClock clock;
  Allocator with_dense(test_vehicle(), dense, clock, SolverKind::kIpopt);
  Allocator with_mumps(test_vehicle(), mumps, clock, SolverKind::kIpopt);
  const ReferenceOperatingPoint hover = reference_operating_points(test_vehicle())[0];
  Wrench desired;
  desired << 1.0, 0.0, -1.1 * test_vehicle().weight_n(), 0.5, -0.3, 0.8;
  const AllocationRequest request = request_at(hover, hover.command, desired);
  const AllocationResult a = with_dense.allocate(request, {});
  const AllocationResult b = with_mumps.allocate(request, {});
  EXPECT_EQ(a.status.outcome, b.status.outcome);
  EXPECT_LT((a.command - b.command).cwiseQuotient(with_dense.last_problem().range).lpNorm<Eigen::Infinity>(), 1e-7);
}

}  // namespace
}  // namespace vtol::allocation
