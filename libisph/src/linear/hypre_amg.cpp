#include "linear/hypre_amg.hpp"
#include "isph/linear/mpi_session.hpp"
#include "linear/boomeramg.hpp"
#include <HYPRE.h>
#include <HYPRE_parcsr_ls.h>
#include <_hypre_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>
#include <algorithm>
#include <mpi.h>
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

hypre_ParVector* make_vector(int n) {
  HYPRE_BigInt starts[2] = {0, n};
  hypre_ParVector* v = hypre_ParVectorCreate(MPI_COMM_SELF, n, starts);
  hypre_ParVectorInitialize(v);
  return v;
}

double* data(hypre_ParVector* v) {
  return hypre_VectorData(hypre_ParVectorLocalVector(v));
}

double entries(hypre_ParCSRMatrix* M) {
  return static_cast<double>(hypre_CSRMatrixNumNonzeros(hypre_ParCSRMatrixDiag(M)) +
                             hypre_CSRMatrixNumNonzeros(hypre_ParCSRMatrixOffd(M)));
}

} // namespace

void fill_blocks(const CsrMatrix& A, int first, const std::vector<int>& offd_columns,
                 hypre_ParCSRMatrix* M) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  const auto local = [&](int c) { return c >= first && c < first + n; };
  hypre_CSRMatrix* d = hypre_ParCSRMatrixDiag(M);
  hypre_CSRMatrix* o = hypre_ParCSRMatrixOffd(M);
  int *di = hypre_CSRMatrixI(d), *dj = hypre_CSRMatrixJ(d), *oi = hypre_CSRMatrixI(o),
      *oj = hypre_CSRMatrixJ(o);
  double *dv = hypre_CSRMatrixData(d), *ov = hypre_CSRMatrixData(o);
  // Each row's place in the two blocks, then the rows (independent) in parallel.
  di[0] = oi[0] = 0;
  for (int r = 0; r < n; ++r) {
    int in_diag = 0;
    for (int e = outer[r]; e < outer[r + 1]; ++e)
      in_diag += local(inner[e]);
    di[r + 1] = di[r] + in_diag;
    oi[r + 1] = oi[r] + (outer[r + 1] - outer[r] - in_diag);
  }
#pragma omp parallel for schedule(static)
  for (int r = 0; r < n; ++r) {
    // The diagonal first where the row has one.
    const bool diagonal =
        std::find(inner + outer[r], inner + outer[r + 1], first + r) != inner + outer[r + 1];
    int kd = di[r] + diagonal, ko = oi[r];
    for (int e = outer[r]; e < outer[r + 1]; ++e) {
      const int c = inner[e];
      if (c == first + r) {
        dj[di[r]] = r, dv[di[r]] = value[e];
      } else if (local(c)) {
        dj[kd] = c - first, dv[kd++] = value[e];
      } else {
        oj[ko] = static_cast<int>(std::lower_bound(offd_columns.begin(), offd_columns.end(), c) -
                                  offd_columns.begin());
        ov[ko++] = value[e];
      }
    }
  }
}

hypre_ParCSRMatrix* to_parcsr(MPI_Comm comm, int first, int global, const CsrMatrix& A) {
  const int n = static_cast<int>(A.rows());
  const int* inner = A.innerIndexPtr();
  const int nnz = static_cast<int>(A.nonZeros());
  std::vector<int> offd_columns;
  for (int e = 0; e < nnz; ++e)
    if (inner[e] < first || inner[e] >= first + n) offd_columns.push_back(inner[e]);
  const int nnz_offd = static_cast<int>(offd_columns.size());
  std::sort(offd_columns.begin(), offd_columns.end());
  offd_columns.erase(std::unique(offd_columns.begin(), offd_columns.end()), offd_columns.end());
  HYPRE_BigInt starts[2] = {first, first + n};
  hypre_ParCSRMatrix* M =
      hypre_ParCSRMatrixCreate(comm, global, global, starts, starts,
                               static_cast<int>(offd_columns.size()), nnz - nnz_offd, nnz_offd);
  hypre_ParCSRMatrixInitialize(M);
  std::copy(offd_columns.begin(), offd_columns.end(), hypre_ParCSRMatrixColMapOffd(M));
  fill_blocks(A, first, offd_columns, M);
  hypre_ParCSRMatrixSetNumNonzeros(M);
  hypre_ParCSRMatrixSetDNumNonzeros(M);
  hypre_MatvecCommPkgCreate(M);
  return M;
}

double cycle_products(HYPRE_Solver amg, MPI_Comm comm) {
  auto* data = reinterpret_cast<hypre_ParAMGData*>(amg);
  const int levels = hypre_ParAMGDataNumLevels(data);
  hypre_ParCSRMatrix** A = hypre_ParAMGDataAArray(data);
  hypre_ParCSRMatrix** P = hypre_ParAMGDataPArray(data);
  double sums[2] = {0.0, entries(A[0])}; // the levels' entries visited, the fine matrix's
  for (int l = 0; l + 1 < levels; ++l)
    sums[0] += 3.0 * entries(A[l]) + 2.0 * entries(P[l]);
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, comm);
  return 1.0 + sums[0] / sums[1];
}

HYPRE_Solver make_boomeramg() {
  HYPRE_Solver amg = nullptr;
  HYPRE_BoomerAMGCreate(&amg);
  HYPRE_BoomerAMGSetMaxIter(amg, 1); // one V-cycle per CG iteration
  HYPRE_BoomerAMGSetTol(amg, 0.0);
  HYPRE_BoomerAMGSetCoarsenType(amg, 10); // HMIS: cheap coarse levels for 2D/3D stencils
  HYPRE_BoomerAMGSetInterpType(amg, 6);   // extended+i interpolation, the HMIS companion
  HYPRE_BoomerAMGSetPMaxElmts(amg, 4);    // keeps the coarse operators sparse
  HYPRE_BoomerAMGSetAggNumLevels(amg, 1); // aggressive coarsening on the first level
  HYPRE_BoomerAMGSetStrongThreshold(amg, 0.25);
  // Forward Gauss-Seidel on the way down, backward on the way up: a symmetric V-cycle (as CG
  // needs) at half the sweeps of symmetric Gauss-Seidel at both (docs/performance.md); the
  // coarsest level solved directly.
  HYPRE_BoomerAMGSetCycleRelaxType(amg, 3, 1);
  HYPRE_BoomerAMGSetCycleRelaxType(amg, 4, 2);
  HYPRE_BoomerAMGSetCycleRelaxType(amg, 9, 3);
  return amg;
}

HYPRE_Solver make_amg_pcg(MPI_Comm comm, HYPRE_Solver amg) {
  HYPRE_Solver pcg = nullptr;
  HYPRE_ParCSRPCGCreate(comm, &pcg);
  HYPRE_PCGSetTwoNorm(pcg, 1);
  HYPRE_PCGSetPrecond(pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                      reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), amg);
  return pcg;
}

AmgResult pcg_result(HYPRE_Solver pcg, double rel_tol) {
  AmgResult out;
  HYPRE_PCGGetNumIterations(pcg, &out.iterations);
  double rel = 0.0;
  HYPRE_PCGGetFinalRelativeResidualNorm(pcg, &rel);
  out.converged = rel <= rel_tol;
  out.relative_residual = rel;
  return out;
}

void start_hypre() {
  static MpiSession session;
}

void start_mpi() {
  start_hypre();
}

struct AmgCg::Impl {
  int n = 0;
  hypre_ParCSRMatrix* A = nullptr; ///< the matrix of the last setup or solve
  hypre_ParVector* b = nullptr;
  hypre_ParVector* x = nullptr;
  HYPRE_Solver pcg = nullptr;
  HYPRE_Solver amg = nullptr;
  double products = 0.0; ///< products_per_iteration() of the current hierarchy

  void release() {
    if (amg) HYPRE_BoomerAMGDestroy(amg);
    if (pcg) HYPRE_ParCSRPCGDestroy(pcg);
    if (A) hypre_ParCSRMatrixDestroy(A);
    if (b) hypre_ParVectorDestroy(b);
    if (x) hypre_ParVectorDestroy(x);
    amg = pcg = nullptr;
    products = 0.0;
    A = nullptr;
    b = x = nullptr;
    n = 0;
    HYPRE_ClearAllErrors();
  }
  void replace_matrix(const CsrMatrix& M) {
    if (A) hypre_ParCSRMatrixDestroy(A);
    A = to_parcsr(MPI_COMM_SELF, 0, n, M);
  }
};

AmgCg::AmgCg() : impl_(std::make_unique<Impl>()) {}

AmgCg::~AmgCg() {
  impl_->release();
}

int AmgCg::size() const {
  return impl_->n;
}

void AmgCg::setup(const CsrMatrix& A) {
  start_hypre();
  auto& I = *impl_;
  I.release();
  I.n = static_cast<int>(A.rows());
  I.replace_matrix(A);
  I.b = make_vector(I.n);
  I.x = make_vector(I.n);
  I.amg = make_boomeramg();
  I.pcg = make_amg_pcg(MPI_COMM_SELF, I.amg);
  std::fill(data(I.b), data(I.b) + I.n, 0.0);
  std::fill(data(I.x), data(I.x) + I.n, 0.0);
  HYPRE_ParCSRPCGSetup(I.pcg, reinterpret_cast<HYPRE_ParCSRMatrix>(I.A),
                       reinterpret_cast<HYPRE_ParVector>(I.b),
                       reinterpret_cast<HYPRE_ParVector>(I.x));
  I.products = cycle_products(I.amg, MPI_COMM_SELF);
}

double AmgCg::products_per_iteration() const {
  return impl_->products;
}

void AmgCg::use(const CsrMatrix& A) {
  auto& I = *impl_;
  if (I.n == 0 || A.rows() != I.n)
    throw std::logic_error("AmgCg::use: matrix size differs from the setup's");
  I.replace_matrix(A);
}

void AmgCg::refresh(const CsrMatrix& A) {
  auto& I = *impl_;
  if (I.n == 0 || A.rows() != I.n ||
      A.nonZeros() != hypre_CSRMatrixNumNonzeros(hypre_ParCSRMatrixDiag(I.A)))
    throw std::logic_error("AmgCg::refresh: matrix pattern differs from the one held");
  fill_blocks(A, 0, {}, I.A);
}

AmgResult AmgCg::solve(const Eigen::VectorXd& b, Eigen::VectorXd& p, double rel_tol, int max_it) {
  auto& I = *impl_;
  if (I.n == 0 || b.size() != I.n || p.size() != I.n)
    throw std::logic_error("AmgCg::solve: vector size differs from the matrix's");
  std::copy(b.data(), b.data() + I.n, data(I.b));
  std::copy(p.data(), p.data() + I.n, data(I.x));
  HYPRE_PCGSetTol(I.pcg, rel_tol);
  HYPRE_PCGSetMaxIter(I.pcg, max_it);
  HYPRE_ParCSRPCGSolve(I.pcg, reinterpret_cast<HYPRE_ParCSRMatrix>(I.A),
                       reinterpret_cast<HYPRE_ParVector>(I.b),
                       reinterpret_cast<HYPRE_ParVector>(I.x));
  const AmgResult out = pcg_result(I.pcg, rel_tol);
  std::copy(data(I.x), data(I.x) + I.n, p.data());
  HYPRE_ClearAllErrors();
  return out;
}

} // namespace isph
