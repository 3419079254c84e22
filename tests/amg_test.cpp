// hypre's AMG-CG as the PPE uses it (libisph/src/linear/hypre_amg.hpp): solutions against a direct
// solve, a hierarchy preconditioning a later matrix, and the cost count the benchmark reports.
#include "linear/hypre_amg.hpp"
#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

namespace {

using isph::CsrMatrix;

/// The 5-point Laplacian of an n x n grid with Dirichlet boundaries, plus `shift` on the diagonal.
CsrMatrix laplacian(int n, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  const auto at = [n](int i, int j) { return i * n + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      t.emplace_back(at(i, j), at(i, j), 4.0 + shift);
      if (i > 0) t.emplace_back(at(i, j), at(i - 1, j), -1.0);
      if (i + 1 < n) t.emplace_back(at(i, j), at(i + 1, j), -1.0);
      if (j > 0) t.emplace_back(at(i, j), at(i, j - 1), -1.0);
      if (j + 1 < n) t.emplace_back(at(i, j), at(i, j + 1), -1.0);
    }
  CsrMatrix A(n * n, n * n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

Eigen::VectorXd direct(const CsrMatrix& A, const Eigen::VectorXd& b) {
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  return ldlt.solve(b);
}

TEST(AmgCg, SolvesThePoissonMatrixToTheDirectSolution) {
  const CsrMatrix A = laplacian(40, 0.0);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
  isph::AmgCg amg;
  amg.setup(A);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(A.rows());
  const auto r = amg.solve(b, p, 1e-10, 100);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.iterations, 20); // AMG: a few iterations whatever the grid (Jacobi-CG needs ~100)
  const Eigen::VectorXd exact = direct(A, b);
  EXPECT_LT((p - exact).norm(), 1e-8 * exact.norm());
}

TEST(AmgCg, AHierarchyPreconditionsALaterMatrixOfTheSameNumbering) {
  const CsrMatrix A0 = laplacian(40, 0.0), A1 = laplacian(40, 0.3);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A0.rows());
  isph::AmgCg amg;
  amg.setup(A0);
  amg.use(A1);
  Eigen::VectorXd p = Eigen::VectorXd::Zero(A1.rows());
  ASSERT_TRUE(amg.solve(b, p, 1e-10, 100).converged);
  const Eigen::VectorXd exact = direct(A1, b); // A1's solution, not A0's
  EXPECT_LT((p - exact).norm(), 1e-8 * exact.norm());
  EXPECT_GT((direct(A0, b) - exact).norm(), 0.1 * exact.norm());
  // The same with A1's values copied into the matrix held (A1 has A0's pattern).
  amg.setup(A0);
  amg.refresh(A1);
  p.setZero();
  ASSERT_TRUE(amg.solve(b, p, 1e-10, 100).converged);
  EXPECT_LT((p - exact).norm(), 1e-8 * exact.norm());
  EXPECT_THROW(amg.refresh(laplacian(40, 0.0).triangularView<Eigen::Lower>()), std::logic_error);
}

TEST(AmgCg, CountsAnIterationInFineMatrixProducts) {
  isph::AmgCg amg;
  EXPECT_EQ(amg.products_per_iteration(), 0.0);
  // A diagonal matrix has no strong couplings: a single level, so only CG's own product.
  CsrMatrix D(100, 100);
  D.setIdentity();
  amg.setup(D);
  EXPECT_DOUBLE_EQ(amg.products_per_iteration(), 1.0);
  // A multigrid hierarchy: at least CG's product and the fine level's three passes, at most a
  // few times that (the coarse levels are smaller).
  amg.setup(laplacian(40, 0.0));
  EXPECT_GT(amg.products_per_iteration(), 4.0);
  EXPECT_LT(amg.products_per_iteration(), 12.0);
}

} // namespace
