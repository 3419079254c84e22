#include "linear/distributed_amg_cg.hpp"
#include "linear/boomeramg.hpp"
#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace isph {

namespace {

/// This rank's block [first, first + n) of a hypre IJ vector holding `values`.
HYPRE_IJVector ij_vector(MPI_Comm comm, int first, const Eigen::VectorXd& values) {
  const int n = static_cast<int>(values.size());
  HYPRE_IJVector v = nullptr;
  HYPRE_IJVectorCreate(comm, first, first + n - 1, &v);
  HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
  HYPRE_IJVectorInitialize(v);
  std::vector<HYPRE_BigInt> rows(n);
  std::iota(rows.begin(), rows.end(), first);
  HYPRE_IJVectorSetValues(v, n, rows.data(), values.data());
  HYPRE_IJVectorAssemble(v);
  return v;
}

} // namespace

AmgResult solve_distributed(MPI_Comm comm, int first_row, const CsrMatrix& A,
                            const Eigen::VectorXd& b, Eigen::VectorXd& p, double rel_tol,
                            int max_it) {
  start_hypre();
  const int n = static_cast<int>(A.rows());
  if (b.size() != n || p.size() != n)
    throw std::logic_error("solve_distributed: vector size differs from the rows held");
  // An empty block is legal in hypre's IJ interface (iupper = ilower - 1).
  HYPRE_IJMatrix M = nullptr;
  HYPRE_IJMatrixCreate(comm, first_row, first_row + n - 1, first_row, first_row + n - 1, &M);
  HYPRE_IJMatrixSetObjectType(M, HYPRE_PARCSR);
  std::vector<int> per_row(n);
  for (int r = 0; r < n; ++r)
    per_row[r] = A.outerIndexPtr()[r + 1] - A.outerIndexPtr()[r];
  HYPRE_IJMatrixSetRowSizes(M, per_row.data());
  HYPRE_IJMatrixInitialize(M);
  std::vector<HYPRE_BigInt> rows(n), cols(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
  std::iota(rows.begin(), rows.end(), first_row);
  HYPRE_IJMatrixSetValues(M, n, per_row.data(), rows.data(), cols.data(), A.valuePtr());
  HYPRE_IJMatrixAssemble(M);
  HYPRE_IJVector B = ij_vector(comm, first_row, b), X = ij_vector(comm, first_row, p);
  HYPRE_ParCSRMatrix parA = nullptr;
  HYPRE_ParVector parB = nullptr, parX = nullptr;
  HYPRE_IJMatrixGetObject(M, reinterpret_cast<void**>(&parA));
  HYPRE_IJVectorGetObject(B, reinterpret_cast<void**>(&parB));
  HYPRE_IJVectorGetObject(X, reinterpret_cast<void**>(&parX));

  HYPRE_Solver amg = make_boomeramg();
  HYPRE_Solver pcg = make_amg_pcg(comm, amg);
  HYPRE_PCGSetTol(pcg, rel_tol);
  HYPRE_PCGSetMaxIter(pcg, max_it);
  HYPRE_ParCSRPCGSetup(pcg, parA, parB, parX);
  HYPRE_ParCSRPCGSolve(pcg, parA, parB, parX);
  const AmgResult out = pcg_result(pcg, rel_tol);
  HYPRE_IJVectorGetValues(X, n, rows.data(), p.data());

  HYPRE_BoomerAMGDestroy(amg);
  HYPRE_ParCSRPCGDestroy(pcg);
  HYPRE_IJVectorDestroy(X);
  HYPRE_IJVectorDestroy(B);
  HYPRE_IJMatrixDestroy(M);
  HYPRE_ClearAllErrors();
  return out;
}

} // namespace isph
