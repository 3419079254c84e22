#pragma once
/// \file hypre_amg.hpp
/// Conjugate gradients preconditioned by one V-cycle of hypre's BoomerAMG (algebraic multigrid),
/// for symmetric positive (semi-)definite matrices. Internal to libisph.
#include "linear/sparse_solver.hpp"
#include <memory>
#include <mpi.h>
#include <vector>

namespace isph {

struct AmgResult {
  int iterations = 0;
  bool converged = false;
  double relative_residual = 0.0; ///< hypre's final |r| / |b|
};

/// Starts MPI (a single process, no launcher needed) and hypre once per process, so that no
/// timed solve pays for it; finalised at exit. hypre runs serially within it.
void start_hypre();

/// AMG-preconditioned CG whose hierarchy outlives a solve: set up once on a matrix, it
/// preconditions later matrices of the same size and numbering whose values and pattern have
/// drifted (the PPE of the next steps). A solve always iterates on the matrix it is given: the
/// fine level's smoothing and CG's products use it, only the coarse levels are those of the
/// setup. The smoother is Gauss-Seidel on the given matrix, forward on the way down and backward
/// on the way up (hypre's relax types 3 and 4), which keeps CG's preconditioner symmetric.
class AmgCg {
public:
  AmgCg();
  ~AmgCg();
  AmgCg(const AmgCg&) = delete;
  AmgCg& operator=(const AmgCg&) = delete;

  /// Builds the hierarchy of A (row-major CSR, every row holding its diagonal) and makes A the
  /// matrix to solve.
  void setup(const CsrMatrix& A);
  /// The size of the matrix the hierarchy was built for; 0 before the first setup.
  int size() const;
  /// Makes A (size() rows) the matrix to solve, on the current hierarchy.
  void use(const CsrMatrix& A);
  /// Takes the values of A, whose pattern is that of the matrix last given to use() or setup().
  void refresh(const CsrMatrix& A);
  /// What one CG iteration costs in products with the fine matrix (SpMV equivalents): CG's own
  /// product plus the V-cycle's two smoothing sweeps, residual and two transfers on every level
  /// but the coarsest, counted as stored entries visited over the fine matrix's entries; 0 before
  /// the first setup.
  double products_per_iteration() const;
  /// Solves A p = b for the matrix of the last use() or setup(), from the guess in p, to
  /// |b - A p| <= rel_tol |b| (two-norm), at most max_it iterations.
  AmgResult solve(const Eigen::VectorXd& b, Eigen::VectorXd& p, double rel_tol, int max_it);
  /// The two-norm of v (DistributedAmgCg's over its ranks).
  double norm(const Eigen::VectorXd& v) const { return v.norm(); }
  /// |b - A x| for A the matrix given to use() or setup().
  double residual_norm(const CsrMatrix& A, const Eigen::VectorXd& b,
                       const Eigen::VectorXd& x) const {
    return (b - A * x).norm();
  }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// AmgCg as a SparseSolver (CG with BoomerAMG, the hierarchy reused by the settings' amg_max_solves
/// and amg_iteration_rise).
std::unique_ptr<SparseSolver> make_amg_cg_solver(const SolverChoice& choice);
/// The same over the ranks of `comm` (DistributedAmgCg; with `jacobi`, the diagonal instead of
/// AMG), for a matrix of each rank's rows with global columns.
std::unique_ptr<SparseSolver> make_distributed_cg_solver(const SolverChoice& choice, MPI_Comm comm,
                                                         bool jacobi);

} // namespace isph
