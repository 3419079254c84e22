#include "linear/distributed_amg_cg.hpp"
#include "linear/boomeramg.hpp"
#include <HYPRE.h>
#include <HYPRE_IJ_mv.h>
#include <_hypre_parcsr_ls.h>
#include <_hypre_parcsr_mv.h>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace isph {

namespace {

/// This rank's block [first, first + n) of a hypre IJ vector.
HYPRE_IJVector ij_vector(MPI_Comm comm, int first, int n) {
  HYPRE_IJVector v = nullptr;
  HYPRE_IJVectorCreate(comm, first, first + n - 1, &v);
  HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
  HYPRE_IJVectorInitialize(v);
  HYPRE_IJVectorAssemble(v);
  return v;
}

double* local_data(HYPRE_IJVector v) {
  void* o = nullptr;
  HYPRE_IJVectorGetObject(v, &o);
  return hypre_VectorData(hypre_ParVectorLocalVector(static_cast<hypre_ParVector*>(o)));
}

HYPRE_ParVector par(HYPRE_IJVector v) {
  void* o = nullptr;
  HYPRE_IJVectorGetObject(v, &o);
  return static_cast<HYPRE_ParVector>(o);
}

} // namespace

struct DistributedAmgCg::Impl {
  MPI_Comm comm;
  bool jacobi;
  int n = 0, first = 0;
  int global = 0;                  ///< the global matrix's rows
  hypre_ParCSRMatrix* A = nullptr; ///< the matrix to solve (that of the last setup or use)
  HYPRE_IJVector b = nullptr, x = nullptr;
  HYPRE_Solver pcg = nullptr, amg = nullptr;
  double products = 1.0;

  void release() {
    if (amg) HYPRE_BoomerAMGDestroy(amg);
    if (pcg) HYPRE_ParCSRPCGDestroy(pcg);
    if (A) hypre_ParCSRMatrixDestroy(A);
    if (b) HYPRE_IJVectorDestroy(b);
    if (x) HYPRE_IJVectorDestroy(x);
    amg = pcg = nullptr;
    A = nullptr;
    b = x = nullptr;
    n = 0;
    products = 1.0;
    HYPRE_ClearAllErrors();
  }
  HYPRE_ParCSRMatrix matrix() const { return reinterpret_cast<HYPRE_ParCSRMatrix>(A); }
};

DistributedAmgCg::DistributedAmgCg(MPI_Comm comm, bool jacobi)
    : impl_(std::make_unique<Impl>(Impl{comm, jacobi})) {
  start_hypre();
}

DistributedAmgCg::~DistributedAmgCg() {
  impl_->release();
}

int DistributedAmgCg::size() const {
  return impl_->n;
}

void DistributedAmgCg::setup(const CsrMatrix& A) {
  auto& I = *impl_;
  I.release();
  I.n = static_cast<int>(A.rows());
  I.first = 0;
  MPI_Exscan(&I.n, &I.first, 1, MPI_INT, MPI_SUM, I.comm);
  int rank = 0;
  MPI_Comm_rank(I.comm, &rank);
  if (rank == 0) I.first = 0; // MPI_Exscan leaves rank 0's result undefined
  I.global = 0;
  MPI_Allreduce(&I.n, &I.global, 1, MPI_INT, MPI_SUM, I.comm);
  I.A = to_parcsr(I.comm, I.first, I.global, A);
  I.b = ij_vector(I.comm, I.first, I.n);
  I.x = ij_vector(I.comm, I.first, I.n);
  if (I.jacobi) {
    HYPRE_ParCSRPCGCreate(I.comm, &I.pcg);
    HYPRE_PCGSetTwoNorm(I.pcg, 1);
    HYPRE_PCGSetPrecond(I.pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_ParCSRDiagScale),
                        reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_ParCSRDiagScaleSetup),
                        nullptr);
  } else {
    I.amg = make_boomeramg();
    I.pcg = make_amg_pcg(I.comm, I.amg);
  }
  HYPRE_ParCSRPCGSetup(I.pcg, I.matrix(), par(I.b), par(I.x));
  if (!I.jacobi) I.products = cycle_products(I.amg, I.comm);
}

void DistributedAmgCg::use(const CsrMatrix& A) {
  auto& I = *impl_;
  if (I.pcg == nullptr || A.rows() != I.n)
    throw std::logic_error("DistributedAmgCg::use: rows differ from the setup's");
  hypre_ParCSRMatrixDestroy(I.A);
  I.A = to_parcsr(I.comm, I.first, I.global, A);
}

double DistributedAmgCg::products_per_iteration() const {
  return impl_->products;
}

AmgResult DistributedAmgCg::solve(const Eigen::VectorXd& b, Eigen::VectorXd& p, double rel_tol,
                                  int max_it) {
  auto& I = *impl_;
  if (I.pcg == nullptr || b.size() != I.n || p.size() != I.n)
    throw std::logic_error("DistributedAmgCg::solve: vector size differs from the rows held");
  std::copy(b.data(), b.data() + I.n, local_data(I.b));
  std::copy(p.data(), p.data() + I.n, local_data(I.x));
  HYPRE_PCGSetTol(I.pcg, rel_tol);
  HYPRE_PCGSetMaxIter(I.pcg, max_it);
  HYPRE_ParCSRPCGSolve(I.pcg, I.matrix(), par(I.b), par(I.x));
  const AmgResult out = pcg_result(I.pcg, rel_tol);
  std::copy(local_data(I.x), local_data(I.x) + I.n, p.data());
  HYPRE_ClearAllErrors();
  return out;
}

double DistributedAmgCg::norm(const Eigen::VectorXd& v) const {
  double s = v.squaredNorm();
  MPI_Allreduce(MPI_IN_PLACE, &s, 1, MPI_DOUBLE, MPI_SUM, impl_->comm);
  return std::sqrt(s);
}

double DistributedAmgCg::residual_norm(const CsrMatrix&, const Eigen::VectorXd& b,
                                       const Eigen::VectorXd& x) const {
  auto& I = *impl_;
  std::copy(x.data(), x.data() + I.n, local_data(I.x));
  std::copy(b.data(), b.data() + I.n, local_data(I.b));
  // b - A x, in b's vector (the next solve copies its own b in).
  HYPRE_ParCSRMatrixMatvec(-1.0, I.matrix(), par(I.x), 1.0, par(I.b));
  const Eigen::Map<const Eigen::VectorXd> r(local_data(I.b), I.n);
  return norm(r);
}

AmgResult solve_distributed(MPI_Comm comm, const CsrMatrix& A, const Eigen::VectorXd& b,
                            Eigen::VectorXd& p, double rel_tol, int max_it, bool jacobi) {
  DistributedAmgCg cg(comm, jacobi);
  cg.setup(A);
  return cg.solve(b, p, rel_tol, max_it);
}

} // namespace isph
