#pragma once
/// \file sparse_solver.hpp
/// One interface for the symmetric sparse systems of the step (the PPE, the implicit viscous
/// solve): a solver is made from the settings by make_sparse_solver(), takes a matrix, solves it
/// from a guess and gives its own verdict. Internal to libisph.
#include "isph/core/config.hpp"
#include "isph/core/state_archive.hpp"
#include <Eigen/SparseCore>
#include <memory>
#include <mpi.h>

namespace isph {

using CsrMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

/// Which solver, and how hard it may try.
struct SolverChoice {
  LinearSolver method = LinearSolver::CG;
  Preconditioner preconditioner = Preconditioner::AMG;
  int max_iterations = 2000;
  /// When an AMG hierarchy is built anew (preconditioner amg; PressureSettings); a solver made
  /// for one system builds it once.
  int amg_max_solves = PressureSettings{}.amg_max_solves;
  double amg_iteration_rise = PressureSettings{}.amg_iteration_rise;
};

/// The outcome of one solve.
struct Solution {
  int iterations = 0;  ///< 1 for a direct solver
  int setups = 0;      ///< preconditioner hierarchies built (AMG)
  double residual = 0; ///< |b - A x| / reference
  /// Products with the matrix, or their cost (an AMG V-cycle counted in fine-matrix products),
  /// the true-residual check included.
  double matrix_products = 0.0;
  /// The verdict: the residual is finite and, for an iterative solver, within 10 times the
  /// tolerance (a Krylov method's recursive residual may stop a little above the true one's
  /// target).
  bool converged = true;
};

/// What the matrix a solver is given has in common with the one it had.
enum class MatrixChange {
  Pattern, ///< a new matrix (its pattern may differ)
  Values,  ///< the same pattern, new values
};

/// A solver of A x = b for a symmetric A (positive definite, or semi-definite with the constant
/// vector as its null space when made for a closed domain).
class SparseSolver {
public:
  virtual ~SparseSolver() = default;
  /// Makes A the matrix to solve; A must outlive the solves that use it.
  void set_matrix(const CsrMatrix& A, MatrixChange change);
  /// Solves from the guess in x to |b - A x| <= tolerance * reference, reference the scale of
  /// the equation (0: |b|; larger where a projection shrank b). A b of zero (or 1e-14 of the
  /// reference) gives x = 0.
  Solution solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                 double reference = 0.0);
  /// Whether the solver iterates to a tolerance (the others factorise).
  virtual bool iterative() const = 0;
  /// The two-norm of a right-hand side or residual (over all ranks, for a solver over several).
  virtual double norm(const Eigen::VectorXd& v) const { return v.norm(); }
  /// The matrices to come are numbered afresh: what the solver kept from earlier ones (an AMG
  /// hierarchy) no longer applies.
  virtual void renumbered() {}
  /// A solver that reuses its preconditioner learns from the iterations that a whole solve (all
  /// the systems of one pressure solve) took when to rebuild it.
  virtual void note_solve(int /*iterations*/) {}
  /// What the solver keeps between solves (an AMG hierarchy's matrix), for a checkpoint.
  virtual void save(StateWriter& w) const;
  /// restore() into a solver made from the same settings; `rows`: the size of the system.
  virtual void restore(StateReader& r, Eigen::Index rows);

protected:
  /// The matrix of the last set_matrix().
  const CsrMatrix& matrix() const { return *A_; }
  /// Solves from the guess in x (b nonzero) with the stopping test |b - A x| <= relative |b| of
  /// the method, aiming at |b - A x| <= target; sets `true_residual` to |b - A x| where it
  /// computed it (else leaves it negative).
  virtual Solution iterate(const Eigen::VectorXd& b, Eigen::VectorXd& x, double relative,
                           double target, double& true_residual) = 0;
  /// Takes the matrix of set_matrix().
  virtual void take(MatrixChange change) = 0;

private:
  const CsrMatrix* A_ = nullptr;
};

/// The solver of the settings. closed: for a closed domain's PPE, whose matrix is singular (p up
/// to a constant, b projected onto the range): the AMG preconditioner (whose coarsest level is
/// solved directly) gives way to Jacobi, the direct solvers fix the mean by a tiny diagonal shift.
/// With a communicator of several ranks, for a matrix of each rank's rows with global columns:
/// CG with AMG or Jacobi only (std::invalid_argument for the others).
std::unique_ptr<SparseSolver> make_sparse_solver(const SolverChoice& choice, bool closed = false,
                                                 MPI_Comm comm = MPI_COMM_NULL);

} // namespace isph
