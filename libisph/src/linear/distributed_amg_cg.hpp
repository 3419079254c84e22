#pragma once
/// \file distributed_amg_cg.hpp
/// CG preconditioned by BoomerAMG over every rank of an MPI communicator, for a system whose rows
/// the ranks share (the PPE with global numbering, owned rows and ghost columns: docs/parallel.md).
/// Internal to libisph.
#include "linear/hypre_amg.hpp"
#include <mpi.h>

namespace isph {

/// AmgCg over the ranks of `comm`: each rank holds a block of consecutive rows of the global
/// matrix, rank after rank (A.rows() of them, its column indices global, A.cols() the global
/// size), and its parts of b and p. As AmgCg, set up on one matrix the hierarchy preconditions the
/// later ones of the same rows (the PPE of the next steps until the particles migrate); a solve
/// iterates on the matrix of the last use(). hypre's ParCSR CG, one V-cycle of make_boomeramg()
/// an iteration (across ranks its Gauss-Seidel is hypre's hybrid one, Jacobi between ranks). With
/// `jacobi` the preconditioner is the diagonal instead (hypre's ParCSRDiagScale), as on one rank
/// for a closed domain's singular matrix. Every call is collective.
class DistributedAmgCg {
public:
  explicit DistributedAmgCg(MPI_Comm comm, bool jacobi = false);
  ~DistributedAmgCg();
  DistributedAmgCg(const DistributedAmgCg&) = delete;
  DistributedAmgCg& operator=(const DistributedAmgCg&) = delete;

  /// Builds the preconditioner of A and makes A the matrix to solve.
  void setup(const CsrMatrix& A);
  /// This rank's rows of the matrix set up; 0 before the first setup.
  int size() const;
  /// Makes A (the same rows) the matrix to solve, on the current hierarchy.
  void use(const CsrMatrix& A);
  /// use(), for an A of the pattern of the last one.
  void refresh(const CsrMatrix& A) { use(A); }
  /// AmgCg::products_per_iteration over all ranks (1 with Jacobi).
  double products_per_iteration() const;
  /// Solves from the guess in p to |b - A p| <= rel_tol |b| over all ranks, at most max_it
  /// iterations.
  AmgResult solve(const Eigen::VectorXd& b, Eigen::VectorXd& p, double rel_tol, int max_it);
  /// The two-norm over all ranks of a vector of this rank's rows.
  double norm(const Eigen::VectorXd& v) const;
  /// |b - A x| over all ranks, A the matrix of the last use() (the argument is not read: it is
  /// the caller's copy of this rank's rows).
  double residual_norm(const CsrMatrix& A, const Eigen::VectorXd& b,
                       const Eigen::VectorXd& x) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// One solve from scratch (setup, then solve) with DistributedAmgCg.
AmgResult solve_distributed(MPI_Comm comm, const CsrMatrix& A, const Eigen::VectorXd& b,
                            Eigen::VectorXd& p, double rel_tol, int max_it, bool jacobi = false);

} // namespace isph
