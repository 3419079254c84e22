#include "linear/sparse_solver.hpp"
#include "isph/core/types.hpp"
#include "linear/hypre_amg.hpp"
#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/UmfPackSupport>
#include <cmath>

namespace isph {

using ColMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

void SparseSolver::set_matrix(const CsrMatrix& A, MatrixChange change) {
  A_ = &A;
  take(change);
}

Solution SparseSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                             double reference) {
  const double bn = norm(b);
  const double scale = reference > 0.0 ? reference : bn;
  Solution s;
  double true_residual = -1.0;
  if (iterative() && (bn <= 1e-14 * scale || bn == 0.0)) {
    x.setZero();
    true_residual = bn;
  } else {
    const double relative = std::min(0.5, reference > 0.0 ? tolerance * reference / bn : tolerance);
    s = iterate(b, x, relative, tolerance * scale, true_residual);
  }
  if (true_residual < 0.0) {
    true_residual = (b - matrix() * x).norm();
    s.matrix_products += 1.0;
  }
  s.residual = scale > 0.0 ? true_residual / scale : true_residual;
  s.converged = std::isfinite(s.residual) && (!iterative() || s.residual <= 10.0 * tolerance);
  return s;
}

void SparseSolver::save(StateWriter& w) const {
  w.value<std::uint8_t>(0); // nothing kept
}

void SparseSolver::restore(StateReader& r, Eigen::Index /*rows*/) {
  if (r.value<std::uint8_t>() != 0)
    throw StateError(r.fmt("the checkpoint holds an AMG hierarchy, which this scene's "
                           "pressure.solver and pressure.preconditioner do not use"));
}

namespace {

/// One of Eigen's Krylov solvers (CG, BiCGSTAB) with its preconditioner, on the matrix in the
/// storage order it reads.
template <class Method, class Matrix>
class KrylovSolver final : public SparseSolver {
public:
  explicit KrylovSolver(int max_iterations) : max_iterations_(max_iterations) {}
  bool iterative() const override { return true; }

private:
  void take(MatrixChange) override {
    if constexpr (std::is_same_v<Matrix, CsrMatrix>) {
      method_.compute(matrix());
    } else {
      copy_ = matrix();
      method_.compute(copy_);
    }
  }
  Solution iterate(const Eigen::VectorXd& b, Eigen::VectorXd& x, double relative, double,
                   double&) override {
    method_.setTolerance(relative);
    method_.setMaxIterations(max_iterations_);
    x = method_.solveWithGuess(b, x);
    Solution s;
    s.iterations = static_cast<int>(method_.iterations());
    s.matrix_products = s.iterations + 1.0; // and the first residual
    return s;
  }
  int max_iterations_;
  Matrix copy_;
  Method method_;
};

/// A direct solver: CHOLMOD's supernodal Cholesky or UMFPACK's LU factorisation.
template <class Factorisation>
class DirectSolver final : public SparseSolver {
public:
  DirectSolver(bool closed, const char* name) : closed_(closed), name_(name) {}
  bool iterative() const override { return false; }

private:
  void take(MatrixChange) override {
    factorise();
    if (method_.info() != Eigen::Success)
      throw BlowUp(std::string(name_) + " could not factorise the PPE matrix");
  }
  void factorise();
  Solution iterate(const Eigen::VectorXd& b, Eigen::VectorXd& x, double, double, double&) override {
    x = method_.solve(b);
    return {1};
  }
  bool closed_;
  const char* name_;
  ColMatrix copy_; ///< the matrix factorised, where the factorisation's solve reads it (UMFPACK)
  Factorisation method_;
};

using Cholmod = Eigen::CholmodSupernodalLLT<ColMatrix, Eigen::Lower>;
using Umfpack = Eigen::UmfPackLU<ColMatrix>;

template <>
void DirectSolver<Cholmod>::factorise() {
  const CsrMatrix& A = matrix();
  // The matrix is symmetric, so its row-major storage read column-major is itself.
  const Eigen::Map<const ColMatrix> Ac(A.rows(), A.cols(), A.nonZeros(), A.outerIndexPtr(),
                                       A.innerIndexPtr(), A.valuePtr());
  if (closed_) method_.setShift(1e-10 * A.diagonal().maxCoeff());
  method_.compute(Ac);
}

template <>
void DirectSolver<Umfpack>::factorise() {
  copy_ = matrix();
  if (closed_) copy_.diagonal().array() += 1e-10 * copy_.diagonal().maxCoeff();
  method_.compute(copy_);
}

template <class Preconditioner>
using Cg = Eigen::ConjugateGradient<CsrMatrix, Eigen::Lower | Eigen::Upper, Preconditioner>;

} // namespace

std::unique_ptr<SparseSolver> make_sparse_solver(const SolverChoice& choice, bool closed,
                                                 MPI_Comm comm) {
  const int it = choice.max_iterations;
  int ranks = 1;
  if (comm != MPI_COMM_NULL) MPI_Comm_size(comm, &ranks);
  if (ranks > 1) {
    const bool amg = choice.preconditioner == Preconditioner::AMG;
    if (choice.method != LinearSolver::CG ||
        !(amg || choice.preconditioner == Preconditioner::Jacobi))
      throw std::invalid_argument("make_sparse_solver: over several ranks, CG with AMG or Jacobi");
    return make_distributed_cg_solver(choice, comm, closed || !amg);
  }
  switch (choice.method) {
  case LinearSolver::CG:
    switch (choice.preconditioner) {
    case Preconditioner::AMG:
      if (!closed) return make_amg_cg_solver(choice);
      [[fallthrough]]; // a closed domain: see make_sparse_solver's doc comment
    case Preconditioner::Jacobi:
      return std::make_unique<KrylovSolver<Cg<Eigen::DiagonalPreconditioner<double>>, CsrMatrix>>(
          it);
    case Preconditioner::IncompleteCholesky:
      return std::make_unique<
          KrylovSolver<Eigen::ConjugateGradient<ColMatrix, Eigen::Lower | Eigen::Upper,
                                                Eigen::IncompleteCholesky<double>>,
                       ColMatrix>>(it);
    case Preconditioner::IncompleteLU:
      break; // not for CG: validate() rejects it
    }
    break;
  case LinearSolver::BiCGSTAB:
    if (choice.preconditioner == Preconditioner::IncompleteLU)
      return std::make_unique<
          KrylovSolver<Eigen::BiCGSTAB<CsrMatrix, Eigen::IncompleteLUT<double>>, CsrMatrix>>(it);
    return std::make_unique<KrylovSolver<Eigen::BiCGSTAB<CsrMatrix>, CsrMatrix>>(it);
  case LinearSolver::Cholmod:
    return std::make_unique<DirectSolver<Cholmod>>(closed, "CHOLMOD");
  case LinearSolver::Umfpack:
    return std::make_unique<DirectSolver<Umfpack>>(closed, "UMFPACK");
  }
  throw std::invalid_argument("make_sparse_solver: a solver and preconditioner validate() rejects");
}

} // namespace isph
