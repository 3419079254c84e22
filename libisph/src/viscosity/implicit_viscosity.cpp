#include "isph/viscosity/implicit_viscosity.hpp"
#include "isph/core/ranks.hpp"
#include "isph/core/seconds_since.hpp"
#include "isph/viscosity/viscosity.hpp"
#include "linear/sparse_solver.hpp"
#include <chrono>
#include <fmt/format.h>

namespace isph {

template <int D>
ViscousStats implicit_predictor(const SphContext<D>& c, const Vec<D>& gravity, double dt,
                                bool log_law, double dx, const ViscositySettings& s,
                                std::vector<Vec<D>>& v_star, const Ranks* ranks) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto& P = c.particles;
  const std::size_t n = P.size(), owned = ranks ? ranks->owned() : n;
  // The row of each fluid particle (-1 elsewhere), over several ranks in the global numbering of
  // the owned fluid particles (a ghost's from its owner).
  std::vector<long> index(n, -1);
  std::vector<int> rows;
  for (std::size_t i = 0; i < owned; ++i)
    if (is_fluid(P.phase[i])) {
      index[i] = static_cast<long>(rows.size());
      rows.push_back(static_cast<int>(i));
    }
  const int unknowns = static_cast<int>(rows.size());
  long total = unknowns;
  if (ranks) {
    const long first = first_numbers(ranks->comm(), unknowns)[ranks->rank()];
    for (const int i : rows)
      index[i] += first;
    ranks->share(index);
    total = ranks->sum(total);
  }
  v_star = P.v;
  if (total == 0) return {};

  // Row r (particle i), times m_i, K = -m_i k dt >= 0:
  //   (m_i + sum_j K_ij + 2 sum_w K_iw) u_i - sum_j K_ij u_j = m_i (v_i + dt a_i) + 2 sum_w K_iw
  //   v_w
  // with a_i = g - grad p / rho, the last step's balance of gravity and pressure.
  std::vector<Vec<D>> pressure_acc(unknowns);
#pragma omp parallel for schedule(static)
  for (int r = 0; r < unknowns; ++r)
    pressure_acc[r] = corrected_pressure_acceleration(c, P.p, rows[r]);
  std::vector<int> offset(unknowns + 1, 0);
#pragma omp parallel for schedule(static)
  for (int r = 0; r < unknowns; ++r) {
    int k = 1;
    c.for_each_pair(rows[r], [&](const Pair<D>& q) { k += index[q.j] >= 0; });
    offset[r + 1] = k;
  }
  for (int r = 0; r < unknowns; ++r)
    offset[r + 1] += offset[r];
  CsrMatrix A(unknowns, static_cast<int>(total));
  A.resizeNonZeros(offset[unknowns]);
  std::copy(offset.begin(), offset.end(), A.outerIndexPtr());
  int* col = A.innerIndexPtr();
  double* val = A.valuePtr();
  std::array<Eigen::VectorXd, D> b, x;
  for (int a = 0; a < D; ++a) {
    b[a].resize(unknowns);
    x[a].resize(unknowns);
  }
  // Columns in ascending order, as Eigen's CSR products need (hypre takes any order): the
  // neighbour lists are sorted and `index` grows with the particle slot, so the diagonal goes in
  // before the first neighbour above it, as in the PPE's assembly.
  double coupling = 0.0; // viscous coupling against mass, max_i (A_ii - m_i) / m_i
#pragma omp parallel for reduction(max : coupling) schedule(static)
  for (int r = 0; r < unknowns; ++r) {
    const std::size_t i = rows[r];
    const double mu_i = P.mu[i] + P.mu_t[i];
    const double mu_w = wall_viscosity(c, i, log_law, dx);
    int k = offset[r];
    int diag = -1;
    const long row = index[i];
    double d = P.m[i];
    Vec<D> rhs = P.m[i] * (P.v[i] + dt * (gravity - pressure_acc[r]));
    c.for_each_pair(i, [&](const Pair<D>& q) {
      const double K = -P.m[i] * viscous_coefficient(c, i, q, mu_i, mu_w) * dt;
      if (index[q.j] >= 0) {
        d += K;
        if (diag < 0 && index[q.j] > row) diag = k++;
        col[k] = static_cast<int>(index[q.j]);
        val[k++] = -K;
      } else {
        d += 2.0 * K;
        rhs += 2.0 * K * P.v[q.j];
      }
    });
    if (diag < 0) diag = k++;
    col[diag] = static_cast<int>(row);
    val[diag] = d;
    coupling = std::max(coupling, d / P.m[i] - 1.0);
    for (int a = 0; a < D; ++a) {
      b[a][r] = rhs[a];
      x[a][r] = P.v[i][a];
    }
  }

  if (ranks) coupling = ranks->max(coupling); // one preconditioner on every rank
  ViscousStats st;
  SolverChoice choice;
  choice.preconditioner = coupling >= 1.0 ? Preconditioner::AMG : Preconditioner::Jacobi;
  choice.max_iterations = s.max_iterations;
  // CG: the system is symmetric positive definite.
  const auto solver = make_sparse_solver(choice, false, ranks ? ranks->comm() : MPI_COMM_NULL);
  solver->set_matrix(A, MatrixChange::Pattern);
  for (int a = 0; a < D; ++a) {
    const Solution sol = solver->solve(b[a], x[a], s.tolerance);
    st.iterations += sol.iterations;
    if (!sol.converged)
      throw BlowUp(fmt::format("implicit viscous solve not converging (component {}: relative "
                               "residual {:.3g} after {} iterations, tolerance {:.3g}); try a "
                               "smaller materials.soil.viscosity_max or time.cfl",
                               a, sol.residual, sol.iterations, s.tolerance));
  }
#pragma omp parallel for schedule(static)
  for (int r = 0; r < unknowns; ++r)
    for (int a = 0; a < D; ++a)
      v_star[rows[r]][a] = x[a][r] + dt * pressure_acc[r][a];
  st.seconds = isph::seconds_since(t0);
  return st;
}

template ViscousStats implicit_predictor<2>(const SphContext<2>&, const Vec<2>&, double, bool,
                                            double, const ViscositySettings&, std::vector<Vec<2>>&,
                                            const Ranks*);
template ViscousStats implicit_predictor<3>(const SphContext<3>&, const Vec<3>&, double, bool,
                                            double, const ViscositySettings&, std::vector<Vec<3>>&,
                                            const Ranks*);

} // namespace isph
