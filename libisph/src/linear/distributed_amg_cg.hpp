#pragma once
/// \file distributed_amg_cg.hpp
/// CG preconditioned by BoomerAMG over every rank of an MPI communicator, for a system whose rows
/// the ranks share (the PPE with global numbering, owned rows and ghost columns: docs/parallel.md).
/// Internal to libisph.
#include "linear/hypre_amg.hpp"
#include <mpi.h>

namespace isph {

/// Solves A p = b, A symmetric positive definite, its rows split over the ranks of `comm` in
/// consecutive blocks: this rank holds rows [first_row, first_row + A.rows()) of the global
/// matrix (A's column indices are global, A.cols() its size), and its parts of b and of p (the
/// guess in, the solution out). hypre's ParCSR CG with one V-cycle of make_boomeramg() a step,
/// to |b - A p| <= rel_tol |b| over all ranks, at most max_it iterations. Collective; the
/// hierarchy is built for this solve.
AmgResult solve_distributed(MPI_Comm comm, int first_row, const CsrMatrix& A,
                            const Eigen::VectorXd& b, Eigen::VectorXd& p, double rel_tol,
                            int max_it);

} // namespace isph
