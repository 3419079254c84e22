// The linear-solver interface the PPE and the implicit viscous solve share
// (libisph/src/linear/sparse_solver.hpp): every solver the settings can name against a direct
// solve, its own verdict, a closed domain's singular matrix, and a checkpoint of the AMG hierarchy.
#include "linear/sparse_solver.hpp"
#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

namespace {

using isph::CsrMatrix;
using isph::LinearSolver;
using isph::Preconditioner;

/// The 5-point Laplacian of an n x n grid: Dirichlet boundaries, or (neumann) none, whose
/// matrix is singular with the constant vector as its null space.
CsrMatrix laplacian(int n, bool neumann = false) {
  std::vector<Eigen::Triplet<double>> t;
  const auto at = [n](int i, int j) { return i * n + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double d = 0.0;
      const auto link = [&](int k, int l) {
        if (k < 0 || l < 0 || k >= n || l >= n) {
          d += neumann ? 0.0 : 1.0;
          return;
        }
        t.emplace_back(at(i, j), at(k, l), -1.0);
        d += 1.0;
      };
      link(i - 1, j), link(i + 1, j), link(i, j - 1), link(i, j + 1);
      t.emplace_back(at(i, j), at(i, j), d);
    }
  CsrMatrix A(n * n, n * n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

struct Case {
  LinearSolver method;
  Preconditioner preconditioner;
};

const Case kCases[] = {{LinearSolver::CG, Preconditioner::AMG},
                       {LinearSolver::CG, Preconditioner::Jacobi},
                       {LinearSolver::CG, Preconditioner::IncompleteCholesky},
                       {LinearSolver::BiCGSTAB, Preconditioner::Jacobi},
                       {LinearSolver::BiCGSTAB, Preconditioner::IncompleteLU},
                       {LinearSolver::Cholmod, Preconditioner::Jacobi},
                       {LinearSolver::Umfpack, Preconditioner::Jacobi}};

TEST(SparseSolver, EverySolverOfTheSettingsMatchesADirectSolve) {
  const CsrMatrix A = laplacian(30);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 2.0);
  const Eigen::VectorXd exact =
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>(Eigen::SparseMatrix<double>(A)).solve(b);
  for (const Case& c : kCases) {
    SCOPED_TRACE(static_cast<int>(c.method) * 10 + static_cast<int>(c.preconditioner));
    const auto solver = isph::make_sparse_solver({c.method, c.preconditioner, 2000, {}});
    solver->set_matrix(A, isph::MatrixChange::Pattern);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const isph::Solution s = solver->solve(b, x, 1e-10);
    EXPECT_TRUE(s.converged);
    EXPECT_LE(s.residual, 1e-9);
    EXPECT_NEAR((b - A * x).norm() / b.norm(), s.residual, 1e-14);
    EXPECT_LT((x - exact).norm(), 1e-7 * exact.norm());
    EXPECT_EQ(s.iterations == 1, !solver->iterative());
    // An iteration's product at least and the true residual's, or (direct) the latter alone.
    EXPECT_GE(s.matrix_products, solver->iterative() ? 2.0 : 1.0);
  }
}

TEST(SparseSolver, ItsVerdictIsNotConvergedWhenTheIterationsRunOut) {
  const CsrMatrix A = laplacian(30);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A.rows());
  for (const Preconditioner p : {Preconditioner::AMG, Preconditioner::Jacobi}) {
    const auto solver = isph::make_sparse_solver({LinearSolver::CG, p, 2, {}});
    solver->set_matrix(A, isph::MatrixChange::Pattern);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const isph::Solution s = solver->solve(b, x, 1e-12);
    EXPECT_FALSE(s.converged);
    EXPECT_GT(s.residual, 1e-11);
    EXPECT_LE(s.iterations, 2);
  }
  // A zero right-hand side is solved by x = 0 without iterating.
  const auto solver = isph::make_sparse_solver({});
  solver->set_matrix(A, isph::MatrixChange::Pattern);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(A.rows());
  const isph::Solution s = solver->solve(Eigen::VectorXd::Zero(A.rows()), x, 1e-8, 1.0);
  EXPECT_TRUE(s.converged);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_EQ(x.norm(), 0.0);
}

TEST(SparseSolver, AClosedDomainsSingularMatrixIsSolvedUpToAConstant) {
  // b in the range (zero mean): every solver made for a closed domain gives a solution whose
  // residual meets the tolerance, even where its open-domain choice (AMG) would break down.
  const CsrMatrix A = laplacian(20, true);
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 3.0);
  b.array() -= b.mean();
  for (const Case& c : kCases) {
    SCOPED_TRACE(static_cast<int>(c.method) * 10 + static_cast<int>(c.preconditioner));
    if (c.preconditioner == Preconditioner::IncompleteCholesky ||
        c.preconditioner == Preconditioner::IncompleteLU)
      continue; // incomplete factorisations of a singular matrix are not promised
    const auto solver = isph::make_sparse_solver({c.method, c.preconditioner, 2000, {}}, true);
    solver->set_matrix(A, isph::MatrixChange::Pattern);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const isph::Solution s = solver->solve(b, x, 1e-8);
    EXPECT_TRUE(s.converged);
    EXPECT_LT((b - A * x).norm(), 1e-6 * b.norm());
  }
}

TEST(SparseSolver, TheAmgHierarchyOfACheckpointSolvesAsTheSavedOne) {
  const CsrMatrix A0 = laplacian(30);
  CsrMatrix A1 = A0;
  A1.diagonal().array() += 0.2;
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(A0.rows());
  const auto saved = isph::make_sparse_solver({});
  saved->set_matrix(A0, isph::MatrixChange::Pattern);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(A0.rows());
  EXPECT_EQ(saved->solve(b, x0, 1e-8).setups, 1);
  isph::StateWriter w;
  saved->save(w);
  const auto restored = isph::make_sparse_solver({});
  isph::StateReader r(w.bytes(), "test");
  restored->restore(r, A0.rows());
  // Both go on with A1 on A0's hierarchy: the same bits, and no new setup.
  Eigen::VectorXd x1 = Eigen::VectorXd::Zero(A0.rows()), x2 = x1;
  saved->set_matrix(A1, isph::MatrixChange::Values);
  restored->set_matrix(A1, isph::MatrixChange::Values);
  const isph::Solution s1 = saved->solve(b, x1, 1e-8), s2 = restored->solve(b, x2, 1e-8);
  EXPECT_EQ(s1.setups + s2.setups, 0);
  EXPECT_EQ(s1.iterations, s2.iterations);
  EXPECT_EQ((x1 - x2).norm(), 0.0);
  // A solver without a hierarchy refuses one.
  isph::StateWriter w2;
  saved->save(w2);
  isph::StateReader r2(w2.bytes(), "test");
  const auto direct =
      isph::make_sparse_solver({LinearSolver::Cholmod, Preconditioner::Jacobi, 1, {}});
  EXPECT_THROW(direct->restore(r2, A0.rows()), isph::StateError);
}

} // namespace
