#pragma once
/// \file hypre_amg.hpp
/// Conjugate gradients preconditioned by one V-cycle of hypre's BoomerAMG (algebraic multigrid),
/// for the symmetric positive (semi-)definite PPE matrix. Internal to libisph.
#include <Eigen/SparseCore>
#include <vector>

namespace isph {

struct AmgResult {
  int iterations = 0;
  bool converged = false;
};

/// Solves A p = b from the guess in p to |b - A p| <= rel_tol |b| (two-norm), at most max_it
/// iterations. A is row-major CSR with 32-bit indices, every row holding its diagonal.
/// Initialises MPI (a single process) on first use; hypre runs serially within it.
AmgResult hypre_amg_cg(const Eigen::SparseMatrix<double, Eigen::RowMajor, int>& A,
                       const Eigen::VectorXd& b, Eigen::VectorXd& p, double rel_tol, int max_it);

/// The same for several right-hand sides b[k] (solutions and guesses in p[k]) of one matrix: one
/// AMG setup, one CG solve each.
std::vector<AmgResult> hypre_amg_cg(const Eigen::SparseMatrix<double, Eigen::RowMajor, int>& A,
                                    const std::vector<const Eigen::VectorXd*>& b,
                                    const std::vector<Eigen::VectorXd*>& p, double rel_tol,
                                    int max_it);

} // namespace isph
