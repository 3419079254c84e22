#include "isph/pressure_poisson.hpp"
#include "isph/operators.hpp"
#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/UmfPackSupport>
#include <chrono>
#include <omp.h>

namespace isph {

using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
using ColMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

template <int D>
struct PressurePoisson<D>::Impl {
  RowMatrix A;
  Eigen::VectorXd b, p;
  std::vector<int> index; ///< unknown number of each particle, -1 when not in the system
};

template <int D>
PressurePoisson<D>::PressurePoisson(const PressureSettings& s)
    : settings_(s), impl_(std::make_unique<Impl>()) {}

template <int D>
PressurePoisson<D>::~PressurePoisson() = default;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

template <class Solver, class Matrix>
void iterate(Solver& solver, const Matrix& A, const Eigen::VectorXd& b, Eigen::VectorXd& p,
             const PressureSettings& s, PressureStats& st) {
  solver.setTolerance(s.tolerance);
  solver.setMaxIterations(s.max_iterations);
  solver.compute(A);
  p = solver.solveWithGuess(b, p);
  st.iterations = static_cast<int>(solver.iterations());
}

} // namespace

template <int D>
PressureStats PressurePoisson<D>::solve(const SphContext<D>& c, const std::vector<Vec<D>>& v_star,
                                        double dt) {
  auto& P = c.particles;
  auto& I = *impl_;
  const std::size_t n = P.size();
  PressureStats st;
  const auto t0 = std::chrono::steady_clock::now();

  // Which particles are unknowns: fluid off the free surface, walls that face fluid.
  I.index.assign(n, -1);
  std::vector<int> wall_faces_fluid(n, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (is_fluid(P.phase[i])) continue;
    for (auto it = c.neighbours.begin(i); it != c.neighbours.end(i); ++it)
      if (is_fluid(P.phase[*it]) &&
          c.domain.separation(P.x[i], P.x[*it]).squaredNorm() <
              c.kernel.support() * c.kernel.support()) {
        wall_faces_fluid[i] = 1;
        break;
      }
  }
  int unknowns = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (is_fluid(P.phase[i]) ? !P.surface[i] : wall_faces_fluid[i]) I.index[i] = unknowns++;
  st.unknowns = unknowns;

  // Row sizes, then rows filled in parallel straight into the compressed storage. A wall row
  // couples to fluid only; a fluid row to every unknown neighbour.
  std::vector<int> rows(unknowns), row_nnz(unknowns + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    if (I.index[i] >= 0) rows[I.index[i]] = static_cast<int>(i);
  auto couples = [&](std::size_t i, std::uint32_t j) {
    return I.index[j] >= 0 && (is_fluid(P.phase[i]) || is_fluid(P.phase[j]));
  };
#pragma omp parallel for schedule(static)
  for (int r = 0; r < unknowns; ++r) {
    const std::size_t i = rows[r];
    int k = 1;
    c.for_each_pair(i, [&](const Pair<D>& q) { k += couples(i, q.j); });
    row_nnz[r + 1] = k;
  }
  for (int r = 0; r < unknowns; ++r) row_nnz[r + 1] += row_nnz[r];

  I.A.resize(unknowns, unknowns);
  I.A.resizeNonZeros(row_nnz[unknowns]);
  std::copy(row_nnz.begin(), row_nnz.end(), I.A.outerIndexPtr());
  int* col = I.A.innerIndexPtr();
  double* val = I.A.valuePtr();
  I.b.resize(unknowns);
  I.p.resize(unknowns);
  // The velocity divergence sees, on wall particles, the fluid's own predicted velocity
  // extended into the wall (Shepard average): the wall's effect on the pressure enters through the
  // wall rows only, never twice.
  std::vector<Vec<D>> v_ext(v_star);
#pragma omp parallel for schedule(static)
  for (std::size_t w = 0; w < n; ++w) {
    if (is_fluid(P.phase[w]) || I.index[w] < 0) continue;
    Vec<D> sum = Vec<D>::Zero();
    double weight = 0.0;
    c.for_each_pair(w, [&](const Pair<D>& q) {
      if (!is_fluid(P.phase[q.j])) return;
      sum += q.W * v_star[q.j];
      weight += q.W;
    });
    v_ext[w] = sum / weight;
  }

#pragma omp parallel for schedule(static)
  for (int r = 0; r < unknowns; ++r) {
    const std::size_t i = rows[r];
    const bool fluid = is_fluid(P.phase[i]);
    int k = row_nnz[r];
    int diag_pos = -1;
    double diag = 0.0, rhs = 0.0, div = 0.0, rho = P.m[i] * c.kernel.W(0.0);
    c.for_each_pair(i, [&](const Pair<D>& q) {
      const std::uint32_t j = q.j;
      if (!fluid && !is_fluid(P.phase[j])) return;
      const double cij = laplacian_coefficient(c, i, q);
      diag += cij;
      if (fluid) {
        div += c.volume(j) * (v_ext[j] - v_ext[i]).dot(q.gradW());
        rho += P.m[j] * q.W;
      } else {
        rhs += cij * P.rho0[j] * (v_star[j] - v_star[i]).dot(q.rij) / dt;
      }
      if (I.index[j] < 0) return; // Dirichlet neighbour, p_j = 0
      if (diag_pos < 0 && I.index[j] > r) {
        diag_pos = k++;
      }
      col[k] = I.index[j];
      val[k] = -cij;
      ++k;
    });
    if (diag_pos < 0) diag_pos = k++;
    col[diag_pos] = r;
    val[diag_pos] = diag;
    if (fluid) {
      // Eq. 18: div((1/rho) grad p) = s  <=>  sum_j c_ij (p_i - p_j) = -s.
      rhs = -(div / dt + settings_.gamma * (P.rho0[i] - rho) / (P.rho0[i] * dt * dt));
      P.rho[i] = rho;
    }
    I.b[r] = rhs;
    I.p[r] = P.p[i];
  }
  st.assemble_seconds = seconds_since(t0);

  const auto t1 = std::chrono::steady_clock::now();
  if (unknowns > 0) {
    switch (settings_.solver) {
    case LinearSolver::CG:
      if (settings_.preconditioner == Preconditioner::IncompleteCholesky) {
        Eigen::ConjugateGradient<ColMatrix, Eigen::Lower | Eigen::Upper,
                                 Eigen::IncompleteCholesky<double>>
            cg;
        ColMatrix Ac = I.A;
        iterate(cg, Ac, I.b, I.p, settings_, st);
      } else {
        Eigen::ConjugateGradient<RowMatrix, Eigen::Lower | Eigen::Upper> cg;
        iterate(cg, I.A, I.b, I.p, settings_, st);
      }
      break;
    case LinearSolver::BiCGSTAB:
      if (settings_.preconditioner == Preconditioner::IncompleteLU) {
        Eigen::BiCGSTAB<RowMatrix, Eigen::IncompleteLUT<double>> bi;
        iterate(bi, I.A, I.b, I.p, settings_, st);
      } else {
        Eigen::BiCGSTAB<RowMatrix> bi;
        iterate(bi, I.A, I.b, I.p, settings_, st);
      }
      break;
    case LinearSolver::Cholmod: {
      // The matrix is symmetric, so its row-major storage read column-major is itself.
      Eigen::Map<const ColMatrix> Ac(unknowns, unknowns, I.A.nonZeros(), I.A.outerIndexPtr(),
                                     I.A.innerIndexPtr(), I.A.valuePtr());
      Eigen::CholmodSupernodalLLT<ColMatrix, Eigen::Lower> llt;
      llt.compute(Ac);
      if (llt.info() != Eigen::Success) throw BlowUp("CHOLMOD could not factorise the PPE matrix");
      I.p = llt.solve(I.b);
      st.iterations = 1;
      break;
    }
    case LinearSolver::Umfpack: {
      ColMatrix Ac = I.A;
      Eigen::UmfPackLU<ColMatrix> lu;
      lu.compute(Ac);
      if (lu.info() != Eigen::Success) throw BlowUp("UMFPACK could not factorise the PPE matrix");
      I.p = lu.solve(I.b);
      st.iterations = 1;
      break;
    }
    }
    const double bn = I.b.norm();
    st.residual = bn > 0.0 ? (I.b - I.A * I.p).norm() / bn : (I.A * I.p).norm();
  }
  st.solve_seconds = seconds_since(t1);

#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) P.p[i] = I.index[i] >= 0 ? I.p[I.index[i]] : 0.0;
  return st;
}

template class PressurePoisson<2>;
template class PressurePoisson<3>;

} // namespace isph
