#pragma once
/// \file boomeramg.hpp
/// The one configuration of hypre's BoomerAMG and of the CG it preconditions, shared by the
/// one-rank and the distributed CG. Internal to libisph's linear solvers (it names hypre's types).
#include "linear/hypre_amg.hpp"
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>
#include <mpi.h>
#include <vector>

namespace isph {

/// hypre's BoomerAMG as CG's preconditioner: one symmetric V-cycle (HMIS coarsening, extended+i
/// interpolation, forward Gauss-Seidel down and backward up, the coarsest level solved directly;
/// docs/performance.md). The caller destroys it (HYPRE_BoomerAMGDestroy).
HYPRE_Solver make_boomeramg();

/// hypre's ParCSR CG on `comm`, converged on the two-norm of the residual, preconditioned by `amg`
/// (make_boomeramg()). The caller destroys it (HYPRE_ParCSRPCGDestroy).
HYPRE_Solver make_amg_pcg(MPI_Comm comm, HYPRE_Solver amg);

/// One CG iteration of the hierarchy `amg` (set up) in fine-matrix products, over all ranks of
/// `comm`: 1 for CG's product, and on each level l but the coarsest 3 nnz(A_l) (a sweep down, the
/// residual, a sweep up) and 2 nnz(P_l) (restriction and interpolation), over nnz(A_0).
double cycle_products(HYPRE_Solver amg, MPI_Comm comm);

/// This rank's rows [first, first + A.rows()) of the global matrix (`global` rows and columns;
/// on one rank first = 0, global = A.rows()) in hypre's ParCSR form, built straight (through
/// hypre's IJ interface it took a quarter of the distributed solve: docs/performance.md): the
/// columns in [first, first + n) go to the diagonal block, with the diagonal first in each row as
/// hypre's smoothers read it, the others to the off-diagonal block over their sorted global
/// numbers. The caller destroys it (hypre_ParCSRMatrixDestroy).
hypre_ParCSRMatrix* to_parcsr(MPI_Comm comm, int first, int global, const CsrMatrix& A);

/// Writes A's rows into M's blocks again (M made by to_parcsr() for A's pattern, `offd_columns`
/// its off-diagonal block's global columns: none on one rank).
void fill_blocks(const CsrMatrix& A, int first, const std::vector<int>& offd_columns,
                 hypre_ParCSRMatrix* M);

/// The last solve of `pcg`: its iterations, and whether its relative residual reached rel_tol.
AmgResult pcg_result(HYPRE_Solver pcg, double rel_tol);

} // namespace isph
