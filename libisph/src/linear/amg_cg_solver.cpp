#include "linear/distributed_amg_cg.hpp"
#include "linear/hypre_amg.hpp"
#include <algorithm>

namespace isph {

namespace {

/// AmgCg (or DistributedAmgCg) as a SparseSolver whose hierarchy serves the matrices that follow
/// (the PPE of the next steps) until a solve needs clearly more iterations than the first one on
/// it, or it has served amg_max_solves solves. A solve is restarted from where CG stopped
/// while the true residual is above the target: CG's recursive residual drifts from the true one on
/// the stiffest systems (water thrown against a wall), where hypre reports convergence at a true
/// residual tens of times the tolerance.
template <class Amg>
class AmgCgSolver final : public SparseSolver {
public:
  template <class... Args>
  explicit AmgCgSolver(const SolverChoice& choice, Args... args) : choice_(choice), amg_(args...) {
    start_hypre();
  }
  bool iterative() const override { return true; }
  double norm(const Eigen::VectorXd& v) const override { return amg_.norm(v); }
  void renumbered() override { stale_ = true; }
  void note_solve(int iterations) override {
    ++solves_since_setup_;
    if (setup_iterations_ < 0) setup_iterations_ = iterations;
    if (iterations > (1.0 + choice_.amg_iteration_rise) * setup_iterations_ + 1.0 ||
        solves_since_setup_ >= choice_.amg_max_solves)
      stale_ = true;
  }
  void save(StateWriter& w) const override;
  void restore(StateReader& r, Eigen::Index rows) override;

private:
  void take(MatrixChange change) override {
    has_matrix_ = false;
    pattern_kept_ = change == MatrixChange::Values;
  }
  Solution iterate(const Eigen::VectorXd& b, Eigen::VectorXd& x, double relative, double target,
                   double& true_residual) override;
  void setup(const CsrMatrix& M) {
    setup_matrix_ = M;
    amg_.setup(setup_matrix_);
    has_matrix_ = true; // M is the matrix to solve until the next set_matrix()
    stale_ = false;
    setup_iterations_ = -1;
    solves_since_setup_ = 0;
  }

  SolverChoice choice_;
  Amg amg_;
  CsrMatrix setup_matrix_;    ///< the matrix the hierarchy was built from (a checkpoint's)
  bool stale_ = true;         ///< set the hierarchy up again before the next solve
  bool has_matrix_ = false;   ///< amg_ holds the matrix of the last set_matrix()
  bool pattern_kept_ = false; ///< that matrix has the pattern of the one amg_ holds
  int setup_iterations_ = -1; ///< iterations of the first solve after the last setup
  int solves_since_setup_ = 0;
};

template <class Amg>
Solution AmgCgSolver<Amg>::iterate(const Eigen::VectorXd& b, Eigen::VectorXd& x, double relative,
                                   double target, double& true_residual) {
  Solution s;
  const CsrMatrix& A = matrix();
  if (stale_ || amg_.size() != A.rows()) {
    setup(A);
    ++s.setups;
  }
  if (!has_matrix_) {
    if (pattern_kept_)
      amg_.refresh(A);
    else
      amg_.use(A);
    has_matrix_ = true;
  }
  const int most = choice_.max_iterations;
  for (int pass = 0; pass < 3 && s.iterations < most; ++pass) {
    const AmgResult r = amg_.solve(b, x, relative, most - s.iterations);
    s.iterations += r.iterations;
    s.matrix_products += r.iterations * amg_.products_per_iteration() + 1.0;
    true_residual = amg_.residual_norm(A, b, x);
    if (true_residual <= target) break;
  }
  return s;
}

template <class Amg>
void AmgCgSolver<Amg>::save(StateWriter& w) const {
  const bool hierarchy = !stale_ && amg_.size() > 0;
  w.value<std::uint8_t>(hierarchy);
  if (!hierarchy) return;
  const CsrMatrix& M = setup_matrix_;
  w.value<std::int64_t>(M.rows());
  w.array(std::vector<int>(M.outerIndexPtr(), M.outerIndexPtr() + M.rows() + 1));
  w.array(std::vector<int>(M.innerIndexPtr(), M.innerIndexPtr() + M.nonZeros()));
  w.array(std::vector<double>(M.valuePtr(), M.valuePtr() + M.nonZeros()));
  w.value(setup_iterations_), w.value(solves_since_setup_);
}

template <class Amg>
void AmgCgSolver<Amg>::restore(StateReader& r, Eigen::Index rows) {
  stale_ = true;
  if (r.value<std::uint8_t>() == 0) return;
  // The hierarchy is rebuilt from the matrix it was built from: the same bits as the saved run's.
  if (r.value<std::int64_t>() != rows)
    throw StateError(r.fmt("the saved AMG matrix does not fit the particles"));
  std::vector<int> outer, inner;
  std::vector<double> values;
  const auto n = static_cast<std::size_t>(rows);
  r.array(outer, n + 1, "the AMG matrix's rows");
  r.array(inner);
  r.array(values, inner.size(), "the AMG matrix's values");
  if (outer.front() != 0 || outer.back() != static_cast<int>(inner.size()))
    throw StateError(r.fmt("the saved AMG matrix is inconsistent"));
  int setup_iterations = 0, solves_since_setup = 0;
  r.value(setup_iterations), r.value(solves_since_setup);
  // A hierarchy saved by one rank does not fit a partition's rows: the first solve builds one.
  if constexpr (std::is_same_v<Amg, DistributedAmgCg>) return;
  CsrMatrix M(rows, rows);
  M.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), M.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), M.innerIndexPtr());
  std::copy(values.begin(), values.end(), M.valuePtr());
  setup(M);
  setup_iterations_ = setup_iterations, solves_since_setup_ = solves_since_setup;
}

} // namespace

std::unique_ptr<SparseSolver> make_amg_cg_solver(const SolverChoice& choice) {
  return std::make_unique<AmgCgSolver<AmgCg>>(choice);
}

std::unique_ptr<SparseSolver> make_distributed_cg_solver(const SolverChoice& choice, MPI_Comm comm,
                                                         bool jacobi) {
  return std::make_unique<AmgCgSolver<DistributedAmgCg>>(choice, comm, jacobi);
}

} // namespace isph
