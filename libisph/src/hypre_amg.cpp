#include "hypre_amg.hpp"
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <memory>
#include <mpi.h>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace isph {

namespace {

/// MPI for hypre: initialised once (one process, no launcher needed), finalised at exit.
struct MpiSession {
  bool owned = false;
  MpiSession() {
    int ready = 0;
    MPI_Initialized(&ready);
    if (!ready) {
      int provided = 0;
      if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        throw std::runtime_error("MPI could not be initialised for the hypre AMG solver");
      owned = true;
    }
    HYPRE_Init();
  }
  ~MpiSession() {
    HYPRE_Finalize();
    int done = 0;
    MPI_Finalized(&done);
    if (owned && !done) MPI_Finalize();
  }
};

void ensure_mpi() {
  static MpiSession session;
}

/// An IJ vector of n values, owned.
struct Vector {
  HYPRE_IJVector ij = nullptr;
  HYPRE_ParVector par = nullptr;
  Vector(int n, const double* values, const int* rows) {
    HYPRE_IJVectorCreate(MPI_COMM_SELF, 0, n - 1, &ij);
    HYPRE_IJVectorSetObjectType(ij, HYPRE_PARCSR);
    HYPRE_IJVectorInitialize(ij);
    HYPRE_IJVectorSetValues(ij, n, rows, values);
    HYPRE_IJVectorAssemble(ij);
    HYPRE_IJVectorGetObject(ij, reinterpret_cast<void**>(&par));
  }
  ~Vector() { HYPRE_IJVectorDestroy(ij); }
};

} // namespace

AmgResult hypre_amg_cg(const Eigen::SparseMatrix<double, Eigen::RowMajor, int>& A,
                       const Eigen::VectorXd& b, Eigen::VectorXd& p, double rel_tol, int max_it) {
  return hypre_amg_cg(A, std::vector<const Eigen::VectorXd*>{&b}, std::vector<Eigen::VectorXd*>{&p},
                      rel_tol, max_it)
      .front();
}

std::vector<AmgResult> hypre_amg_cg(const Eigen::SparseMatrix<double, Eigen::RowMajor, int>& A,
                                    const std::vector<const Eigen::VectorXd*>& b,
                                    const std::vector<Eigen::VectorXd*>& p, double rel_tol,
                                    int max_it) {
  ensure_mpi();
  const int n = static_cast<int>(A.rows());
  std::vector<int> rows(n), ncols(n);
  std::iota(rows.begin(), rows.end(), 0);
  for (int r = 0; r < n; ++r)
    ncols[r] = A.outerIndexPtr()[r + 1] - A.outerIndexPtr()[r];

  HYPRE_IJMatrix ij;
  HYPRE_IJMatrixCreate(MPI_COMM_SELF, 0, n - 1, 0, n - 1, &ij);
  HYPRE_IJMatrixSetObjectType(ij, HYPRE_PARCSR);
  HYPRE_IJMatrixSetRowSizes(ij, ncols.data());
  HYPRE_IJMatrixInitialize(ij);
  HYPRE_IJMatrixSetValues(ij, n, ncols.data(), rows.data(), A.innerIndexPtr(), A.valuePtr());
  HYPRE_IJMatrixAssemble(ij);
  HYPRE_ParCSRMatrix par;
  HYPRE_IJMatrixGetObject(ij, reinterpret_cast<void**>(&par));
  std::vector<std::unique_ptr<Vector>> vb, vx;
  for (std::size_t k = 0; k < b.size(); ++k) {
    vb.push_back(std::make_unique<Vector>(n, b[k]->data(), rows.data()));
    vx.push_back(std::make_unique<Vector>(n, p[k]->data(), rows.data()));
  }

  HYPRE_Solver pcg, amg;
  HYPRE_ParCSRPCGCreate(MPI_COMM_SELF, &pcg);
  HYPRE_PCGSetTol(pcg, rel_tol);
  HYPRE_PCGSetMaxIter(pcg, max_it);
  HYPRE_PCGSetTwoNorm(pcg, 1);
  HYPRE_BoomerAMGCreate(&amg);
  HYPRE_BoomerAMGSetMaxIter(amg, 1); // one V-cycle per CG iteration
  HYPRE_BoomerAMGSetTol(amg, 0.0);
  HYPRE_BoomerAMGSetCoarsenType(amg, 10); // HMIS: cheap coarse levels for 2D/3D stencils
  HYPRE_BoomerAMGSetInterpType(amg, 6);   // extended+i interpolation, the HMIS companion
  HYPRE_BoomerAMGSetPMaxElmts(amg, 4);    // keeps the coarse operators sparse
  HYPRE_BoomerAMGSetAggNumLevels(amg, 1); // aggressive coarsening on the first level
  HYPRE_BoomerAMGSetStrongThreshold(amg, 0.25);
  HYPRE_BoomerAMGSetRelaxType(amg, 8); // symmetric l1-Gauss-Seidel: keeps CG's symmetry
  HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                      reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
  // One setup (the AMG hierarchy) for every right-hand side.
  HYPRE_ParCSRPCGSetup(pcg, par, vb.front()->par, vx.front()->par);
  std::vector<AmgResult> out(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    HYPRE_ParCSRPCGSolve(pcg, par, vb[k]->par, vx[k]->par);
    HYPRE_PCGGetNumIterations(pcg, &out[k].iterations);
    double rel = 0.0;
    HYPRE_PCGGetFinalRelativeResidualNorm(pcg, &rel);
    out[k].converged = rel <= rel_tol;
    HYPRE_IJVectorGetValues(vx[k]->ij, n, rows.data(), p[k]->data());
  }
  HYPRE_BoomerAMGDestroy(amg);
  HYPRE_ParCSRPCGDestroy(pcg);
  HYPRE_IJMatrixDestroy(ij);
  HYPRE_ClearAllErrors();
  return out;
}

} // namespace isph
