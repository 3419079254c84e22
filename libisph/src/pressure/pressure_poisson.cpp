#include "isph/pressure/pressure_poisson.hpp"
#include "isph/core/operators.hpp"
#include "isph/core/ordered_sum.hpp"
#include "isph/core/ranks.hpp"
#include "isph/core/seconds_since.hpp"
#include "isph/pressure/wall_condition.hpp"
#include "linear/distributed_amg_cg.hpp"
#include "linear/sparse_solver.hpp"
#include <chrono>
#include <cmath>
#include <limits>
#include <omp.h>
#include <optional>

namespace isph {

template <int D>
struct PressurePoisson<D>::Impl {
  CsrMatrix A;
  Eigen::VectorXd b, p;
  std::vector<int> index; ///< the row of each unknown (its particle's), -1 when held at p = 0
  /// Rows with couplings (fluid off the free surface, walls that face fluid, held or not): the
  /// pattern of A, fixed for a step.
  std::vector<std::uint8_t> coupled;
  std::vector<std::uint8_t> anchored; ///< unknowns coupled to a p = 0 (free-surface) neighbour
  /// Particles of the islands pinned this step (pin_islands): their fluid keeps its negative
  /// pressure.
  std::vector<std::uint8_t> in_island;
  std::vector<double> diagonal; ///< each unknown's diagonal (0 for rows held at p = 0)
  std::vector<int> diag_at;     ///< where each row's diagonal is stored in A
  /// Unit normals pointing into the fluid: of each wall particle that faces fluid, towards the
  /// fluid; of each fluid particle next to a boundary, that boundary's (boundary_normal).
  std::vector<Vec<D>> normal;
  std::vector<std::uint8_t> sees_one_body; ///< fluid whose boundary neighbours are of one body
  /// With pressure.divergence split (else empty), of each fluid particle its predicted velocity
  /// less its linear reconstruction (0 elsewhere): the part of the divergence taken in the sum
  /// form (fill_row).
  std::vector<Vec<D>> remainder;
  bool closed = false; ///< no Dirichlet condition anywhere: p up to a constant
  /// sqrt(unknowns) / dt^2: |b - A p| over it is the RMS density change a step the solve leaves.
  double reference = 0.0;
  /// The system has a row for every particle, in store order, so that its size and numbering
  /// change only when the store is reordered (Morton): the AMG hierarchy of one step then
  /// preconditions the next ones, and p (unclamped) warm-starts the next solve.
  std::unique_ptr<SparseSolver> solver; ///< pressure.solver, for a system with a free surface
  std::unique_ptr<SparseSolver> closed_solver; ///< the same for a closed domain (singular A)
  /// How A changed since a solver last took it (assemble(), reassemble_rows()); none: it holds A.
  std::optional<MatrixChange> matrix_change;
  std::vector<std::uint32_t> ids; ///< particle ids in the numbering of p and of the hierarchy
  /// Over several ranks: A's owned rows with global columns, the matrix the solvers take.
  CsrMatrix owned_rows;
  bool have_solution = false; ///< p holds the last solve's pressures in that numbering

  /// The unclamped pressure of particle j in the last solution (0 off the system).
  double solution(std::size_t j) const {
    return index[j] >= 0 ? p[static_cast<Eigen::Index>(j)] : 0.0;
  }
};

template <int D>
PressurePoisson<D>::PressurePoisson(const PressureSettings& s)
    : settings_(s), impl_(std::make_unique<Impl>()) {
  // Made here, with the run (MPI and hypre start with the AMG solver), not inside the first
  // (timed) solve.
  const SolverChoice choice{s.solver, s.preconditioner, s.max_iterations, s.amg_max_solves,
                            s.amg_iteration_rise};
  impl_->solver = make_sparse_solver(choice);
  impl_->closed_solver = make_sparse_solver(choice, true);
}

template <int D>
PressurePoisson<D>::~PressurePoisson() = default;

template <int D>
void PressurePoisson<D>::distribute(const Ranks* ranks) {
  ranks_ = ranks;
  if (!ranks_) return;
  const PressureSettings& s = settings_;
  const SolverChoice choice{s.solver, s.preconditioner, s.max_iterations, s.amg_max_solves,
                            s.amg_iteration_rise};
  impl_->solver = make_sparse_solver(choice, false, ranks_->comm());
  impl_->closed_solver = make_sparse_solver(choice, true, ranks_->comm());
}

namespace {

/// How much looser than pressure.density_error the first pass of an active-set update is solved
/// (its pressures only decide which walls are held; docs/performance.md).
constexpr double kSetLooser = 100.0;
/// How much tighter a preconditioner without a coarse correction solves (measured on the 3D tank).
constexpr double kOneLevelTighter = 1e-3;

/// Whether a fluid particle of height height_a and id id_a pins an island before one of height_b
/// and id_b (pin_islands): the higher, or of equal heights the smaller id.
bool pins_before(double height_a, std::uint32_t id_a, double height_b, std::uint32_t id_b) {
  return height_a != height_b ? height_a > height_b : id_a < id_b;
}

} // namespace

template <int D>
PressureStats PressurePoisson<D>::solve(const SphContext<D>& c, const std::vector<Vec<D>>& v_star,
                                        double dt, ActiveSet mode) {
  auto& P = c.particles;
  auto& I = *impl_;
  const std::size_t n = P.size();
  PressureStats st;

  // Walls that face fluid, and the fluid's predicted velocity extended into them (Shepard
  // average): the velocity divergence sees the fluid's own field there, so that the wall acts on
  // the pressure through the wall rows only, never twice. With pressure.divergence split the
  // fluid's own velocity is split into its linear reconstruction (v_ext) and the remainder.
  std::vector<std::uint8_t> faces_fluid(n, 0);
  std::vector<Vec<D>> v_ext(v_star);
  I.normal.assign(n, Vec<D>::Zero());
  I.sees_one_body.assign(n, 0);
  const bool split = settings_.divergence == PressureDivergence::Split;
  I.remainder.assign(split ? n : 0, Vec<D>::Zero());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (is_fluid(P.phase[i])) {
      I.sees_one_body[i] = boundary_normal(c, i, I.normal[i]);
      if (split) {
        v_ext[i] = linear_reconstruction(c, v_star, i);
        I.remainder[i] = v_star[i] - v_ext[i];
      }
    } else if (c.fluid_average(i, v_star, v_ext[i])) {
      faces_fluid[i] = 1;
      Vec<D> normal = Vec<D>::Zero();
      c.for_each_pair(i, [&](const Pair<D>& q) {
        if (is_fluid(P.phase[q.j])) normal += c.volume(q.j) * q.gradW();
      });
      I.normal[i] = normal.normalized();
    }
  }
  if (ranks_) {
    ranks_->share(faces_fluid), ranks_->share(v_ext);
    ranks_->share(I.normal), ranks_->share(I.sees_one_body);
    if (split) ranks_->share(I.remainder);
  }

  // A new numbering (a Morton reorder, a migration over ranks) starts afresh: the last solution
  // and the hierarchy belong to the old one.
  const bool renumbered = !I.have_solution || I.ids.size() != n ||
                          I.p.size() != static_cast<Eigen::Index>(c.neighbours.active()) ||
                          !std::equal(I.ids.begin(), I.ids.end(), P.id.begin());
  if (ranks_ ? ranks_->any(renumbered) : renumbered) {
    I.ids.assign(P.id.begin(), P.id.end());
    I.have_solution = false;
    I.solver->renumbered();
  }

  // Active set for p >= 0 on walls: a wall above the water line would extrapolate a negative
  // (sucking) pressure; it is held at p = 0 instead. The set carries over between steps in
  // `pressure_condition` (so usually one pass). Walls are released only in the first pass and the
  // set then only grows, so that it settles (an update that may also release cycles); the last
  // solve is always that of the final set, so that pressure and set agree. A pass after the first
  // starts from the previous pass's unclamped solution, on the same AMG hierarchy. Each rule's
  // measured reason: docs/method.md, "The wall condition's rules".
  constexpr int max_solves = 6;
  const bool update = mode == ActiveSet::Update;
  // The first pass of an update decides the set only: it is solved to a rough tolerance, then
  // either solved on (the set stood) or the next pass starts from it, so that a step costs about
  // one solve's iterations whether or not the set changed.
  const bool iterative = is_iterative(settings_.solver);
  // A one-level preconditioner (Jacobi, also a closed domain's) leaves the smooth part of the
  // pressure's error, whose gradient moves the water though its residual is small: it solves to
  // kOneLevelTighter of the target (docs/method.md, "The PPE's stopping criterion").
  const auto target = [&] {
    const bool amg = !I.closed && settings_.preconditioner == Preconditioner::AMG;
    return settings_.density_error * (amg ? 1.0 : kOneLevelTighter);
  };
  std::vector<std::uint8_t> changed;
  for (int pass = 0;; ++pass) {
    if (pass == 0)
      assemble(c, v_star, v_ext, faces_fluid, dt, st);
    else
      reassemble_rows(c, v_star, v_ext, faces_fluid, changed, dt, st);
    // Islands appear only with the step's new free surface: a later pass holds walls (Dirichlet
    // rows, which anchor what they touch) or releases walls beside anchored water.
    if (pass == 0) I.in_island.assign(n, 0);
    if (pass == 0 && !I.closed && (ranks_ ? pin_islands_over_ranks(P) : pin_islands(P)))
      assemble(c, v_star, v_ext, faces_fluid, dt, st);
    ++st.solves;
    const bool first = update && iterative && pass == 0 && !I.closed;
    solve_system(P, st, first ? kSetLooser * target() : target());
    if (I.closed || !update || pass + 1 == max_solves) break; // closed: no water line
    if (!update_held_walls(c, v_star, faces_fluid, dt, pass == 0, changed)) {
      if (first) solve_system(P, st, target());
      break;
    }
    st.active_set_changed = true;
  }
  if (!I.closed) I.solver->note_solve(st.iterations);
  // With pressure.clamp_negative the fixed walls apply no suction either: deep walls are not
  // held, so water leaving a fixed wall bodily would meet the wall's suction. Only what the
  // corrector applies is clamped (the rows keep the solution's values), and only once the set is
  // final, since every pass's hold test reads the walls' unclamped pressures. Structures and the
  // elastic soil keep their suction (density_and_free_surface). Measured reasons: docs/method.md,
  // "The wall condition's rules".
  if (!I.closed && settings_.clamp_negative) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (P.phase[i] == Phase::Wall) P.p[i] = std::max(0.0, P.p[i]);
  }
  return st;
}

template <int D>
bool PressurePoisson<D>::update_held_walls(const SphContext<D>& c,
                                           const std::vector<Vec<D>>& v_star,
                                           const std::vector<std::uint8_t>& faces_fluid, double dt,
                                           bool release, std::vector<std::uint8_t>& changed) {
  auto& P = c.particles;
  const auto& I = *impl_;
  const std::size_t n = P.size();
  changed.assign(n, 0);
  bool any = false;
#pragma omp parallel for schedule(static) reduction(|| : any)
  for (std::size_t w = 0; w < n; ++w) {
    if (is_fluid(P.phase[w]) || !faces_fluid[w]) continue;
    auto& state = P.pressure_condition[w];
    if (state != PressureCondition::DryWall) {
      // Only a wall at the water line (at_water_line) is held: under water a negative wall
      // pressure is the wall condition's normal term amplifying the noise of the fluid's normal
      // velocity (rho v_n r_n / dt), not water leaving the wall (docs/method.md, "The wall
      // condition's rules").
      if (I.solution(w) < 0.0 && at_water_line(c, w)) {
        state = PressureCondition::DryWall;
        changed[w] = 1;
        any = true;
      }
      continue;
    }
    if (!release) continue;
    // Released with hysteresis (its extrapolated pressure must exceed the hydrostatic pressure of
    // half a smoothing length), so that walls at the water line do not flicker wet and dry. The
    // fluid's pressures are the solution's, before pressure.clamp_negative: from clamped zeros
    // beside a held wall, water in tension would read as a positive pressure and release it.
    double num = 0.0, den = 0.0, accel = 0.0;
    c.for_each_pair(w, [&](const Pair<D>& q) {
      if (!is_fluid(P.phase[q.j])) return;
      const double cwf = laplacian_coefficient(c, w, q);
      num += cwf * (I.solution(q.j) + wall_target(c, v_star, I.normal, I.sees_one_body, w, q, dt));
      den += cwf;
      accel = std::max(accel, P.rho0[q.j] * (v_star[q.j] - P.v[q.j]).norm() / dt);
    });
    if (den > 0.0 && num > 0.5 * c.kernel.h() * accel * den) {
      state = PressureCondition::Solved;
      changed[w] = 1;
      any = true;
    }
  }
  if (!ranks_) return any;
  // What the ghosts decided (from their part of a support) is replaced by their owners' decisions.
  ranks_->share(changed), ranks_->share(P.pressure_condition);
  const auto owned = static_cast<std::ptrdiff_t>(ranks_->owned());
  return ranks_->any(std::find(changed.begin(), changed.begin() + owned, 1) !=
                     changed.begin() + owned);
}

template <int D>
void PressurePoisson<D>::assemble(const SphContext<D>& c, const std::vector<Vec<D>>& v_star,
                                  const std::vector<Vec<D>>& v_ext,
                                  const std::vector<std::uint8_t>& faces_fluid, double dt,
                                  PressureStats& st) {
  auto& P = c.particles;
  auto& I = *impl_;
  const std::size_t n = P.size();
  const auto t0 = std::chrono::steady_clock::now();

  // Rows with couplings: fluid off the free surface and every wall that faces fluid, held at
  // p = 0 or not, so that holding or releasing a wall changes values only (reassemble_rows).
  // Every other particle keeps a row of its own, p = 0 (the diagonal at the mean scale, so that
  // it neither helps nor hurts the solvers), which fixes the system's size and numbering.
  I.coupled.assign(n, 0);
  I.index.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const bool solved = P.pressure_condition[i] == PressureCondition::Solved;
    I.coupled[i] = is_fluid(P.phase[i]) ? solved : faces_fluid[i];
    if (I.coupled[i] && solved) I.index[i] = static_cast<int>(i);
  }

  // Row sizes, then rows filled in parallel straight into the compressed storage. A wall row
  // couples to fluid only; a fluid row to every coupled neighbour.
  // Rows for the particles with neighbour lists: the dormant walls after them are at p = 0.
  const int rows = static_cast<int>(c.neighbours.active());
  std::vector<int> row_nnz(rows + 1, 0);
#pragma omp parallel for schedule(static)
  for (int r = 0; r < rows; ++r) {
    int k = 1;
    if (I.coupled[r])
      c.for_each_pair(r, [&](const Pair<D>& q) {
        k += I.coupled[q.j] && (is_fluid(P.phase[r]) || is_fluid(P.phase[q.j]));
      });
    row_nnz[r + 1] = k;
  }
  for (int r = 0; r < rows; ++r)
    row_nnz[r + 1] += row_nnz[r];
  I.A.resize(rows, rows);
  I.A.resizeNonZeros(row_nnz[rows]);
  std::copy(row_nnz.begin(), row_nnz.end(), I.A.outerIndexPtr());
  I.b.resize(rows);
  I.diagonal.resize(rows);
  I.diag_at.resize(rows);
  I.anchored.assign(rows, 0);
  if (I.p.size() != rows) I.p = Eigen::VectorXd::Zero(rows);
#pragma omp parallel for schedule(static)
  for (int r = 0; r < rows; ++r)
    fill_row(c, v_star, v_ext, dt, r);
  finish_assembly(P, faces_fluid, dt, st);
  I.matrix_change = MatrixChange::Pattern;
  st.assemble_seconds += seconds_since(t0);
}

template <int D>
void PressurePoisson<D>::reassemble_rows(const SphContext<D>& c, const std::vector<Vec<D>>& v_star,
                                         const std::vector<Vec<D>>& v_ext,
                                         const std::vector<std::uint8_t>& faces_fluid,
                                         const std::vector<std::uint8_t>& changed, double dt,
                                         PressureStats& st) {
  auto& P = c.particles;
  auto& I = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  // The changed walls' rows and those of the fluid beside them, which lose or gain the wall.
  std::vector<std::uint8_t> dirty(P.size(), 0);
  for (std::size_t w = 0; w < P.size(); ++w) {
    if (!changed[w]) continue;
    I.index[w] = c.dry_wall(w) ? -1 : static_cast<int>(w);
    dirty[w] = 1;
    c.for_each_pair(w, [&](const Pair<D>& q) { dirty[q.j] |= I.coupled[q.j]; });
  }
  std::vector<int> rows;
  for (std::size_t r = 0; r < P.size(); ++r)
    if (dirty[r]) rows.push_back(static_cast<int>(r));
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < rows.size(); ++k)
    fill_row(c, v_star, v_ext, dt, rows[k]);
  finish_assembly(P, faces_fluid, dt, st);
  I.matrix_change = MatrixChange::Values;
  st.assemble_seconds += seconds_since(t0);
}

template <int D>
void PressurePoisson<D>::fill_row(const SphContext<D>& c, const std::vector<Vec<D>>& v_star,
                                  const std::vector<Vec<D>>& v_ext, double dt, int r) {
  auto& P = c.particles;
  auto& I = *impl_;
  const std::size_t i = r;
  const int k0 = I.A.outerIndexPtr()[r];
  int* col = I.A.innerIndexPtr();
  double* val = I.A.valuePtr();
  I.anchored[r] = 0;
  const bool unknown = I.index[i] >= 0;
  if (!unknown) {
    I.b[r] = 0.0;
    I.p[r] = 0.0;
    I.diagonal[r] = 0.0;
  }
  if (!I.coupled[i]) {
    col[k0] = r;
    I.diag_at[r] = k0;
    return;
  }
  const bool fluid = is_fluid(P.phase[i]);
  int k = k0;
  int diag_pos = -1;
  double diag = 0.0, rhs = 0.0, div = 0.0;
  c.for_each_pair(i, [&](const Pair<D>& q) {
    const std::uint32_t j = q.j;
    if (!fluid && !is_fluid(P.phase[j])) return;
    // A held wall (or every neighbour of a held wall's row) keeps its place, at 0.
    const bool coupling = unknown && !c.dry_wall(j);
    if (I.coupled[j] && diag_pos < 0 && static_cast<int>(j) > r) diag_pos = k++;
    if (!coupling) {
      if (I.coupled[j]) col[k] = static_cast<int>(j), val[k++] = 0.0;
      return;
    }
    // A wall out of the system (no fluid within its support: a pair at the support's edge, W = 0)
    // is no boundary condition; only uncoupled fluid (the free surface) anchors the pressure.
    if (!I.coupled[j] && !is_fluid(P.phase[j])) return;
    const double cij = laplacian_coefficient(c, i, q);
    diag += cij;
    if (fluid) {
      // The linear part in the difference form (exact for it in any support); with
      // pressure.divergence split the remainder in the sum form, the adjoint of the corrector's
      // difference-form gradient, so that the projection takes kinetic energy out of the
      // remainder where the support is cut (docs/method.md, "The PPE's divergence").
      Vec<D> u = v_ext[j] - v_ext[i];
      if (!I.remainder.empty()) u += I.remainder[j] + I.remainder[i];
      div += c.volume(j) * u.dot(q.gradW());
    } else {
      rhs += cij * wall_target(c, v_star, I.normal, I.sees_one_body, i, q, dt);
    }
    if (!I.coupled[j]) { // Dirichlet neighbour (the free surface), p_j = 0
      I.anchored[r] = 1;
      return;
    }
    col[k] = static_cast<int>(j);
    val[k++] = -cij;
  });
  if (diag_pos < 0) diag_pos = k++;
  col[diag_pos] = r;
  I.diag_at[r] = diag_pos;
  if (!unknown) return; // a held wall: its diagonal is set with the identity rows'
  val[diag_pos] = diag;
  I.diagonal[r] = diag;
  if (fluid) {
    // Eq. 18: div((1/rho) grad p) = s  <=>  sum_j c_ij (p_i - p_j) = -s.
    rhs = -(div / dt + settings_.gamma * (P.rho0[i] - P.rho[i]) / (P.rho0[i] * dt * dt));
  }
  I.b[r] = rhs;
  if (!I.have_solution) I.p[r] = P.p[i];
}

template <int D>
void PressurePoisson<D>::finish_assembly(const Particles<D>& P,
                                         const std::vector<std::uint8_t>& faces_fluid, double dt,
                                         PressureStats& st) {
  auto& I = *impl_;
  const int rows = static_cast<int>(I.b.size());
  // Over several ranks the sums are over the owned rows, then over the ranks.
  const int owned = ranks_ ? static_cast<int>(ranks_->owned()) : rows;
  long unknowns = 0, fixed = 0;
#pragma omp parallel for schedule(static) reduction(+ : unknowns, fixed)
  for (int r = 0; r < owned; ++r) {
    unknowns += I.index[r] >= 0;
    fixed += P.pressure_condition[r] != PressureCondition::Solved &&
             (is_fluid(P.phase[r]) || faces_fluid[r]);
  }
  double diagonal_sum = ordered_sum(static_cast<std::size_t>(owned), 0.0,
                                    [&](std::size_t r) { return I.diagonal[r]; });
  if (ranks_) {
    unknowns = ranks_->sum(unknowns), fixed = ranks_->sum(fixed);
    diagonal_sum = ranks_->sum(diagonal_sum);
  }
  st.unknowns = static_cast<int>(unknowns);
  const double scale = unknowns > 0 ? diagonal_sum / unknowns : 1.0;
  double* val = I.A.valuePtr();
#pragma omp parallel for schedule(static)
  for (int r = 0; r < rows; ++r)
    if (I.index[r] < 0) val[I.diag_at[r]] = scale;
  // A closed domain (no free surface, no dry wall) leaves p defined up to a constant: the matrix
  // has the constant vector (over the unknowns) as its null space, so the right-hand side is
  // projected onto the range (zero mean over the unknowns), which CG then keeps; the direct
  // solvers get the pressure at its mean fixed by a tiny diagonal shift. A constant in p changes
  // no pressure gradient.
  I.closed = fixed == 0 && unknowns > 0;
  const auto over_ranks = [&](double v) { return ranks_ ? ranks_->sum(v) : v; };
  I.reference = std::sqrt(static_cast<double>(std::max(1L, unknowns))) / (dt * dt);
  if (I.closed) {
    const double mean = over_ranks(I.b.head(owned).sum()) / static_cast<double>(unknowns);
    for (int r = 0; r < rows; ++r)
      if (I.index[r] >= 0) I.b[r] -= mean;
  }
}

template <int D>
bool PressurePoisson<D>::pin_islands(Particles<D>& P) {
  auto& I = *impl_;
  const int rows = static_cast<int>(I.b.size());
  std::vector<int> component(rows, -1), stack;
  std::vector<std::uint8_t> pinned_from(rows, 0); // the seeds of the islands pinned
  bool pinned = false;
  for (int seed = 0; seed < rows; ++seed) {
    if (component[seed] >= 0 || I.index[seed] < 0) continue;
    bool anchored = false;
    int fluid_row = -1;
    component[seed] = seed;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const int r = stack.back();
      stack.pop_back();
      anchored = anchored || I.anchored[r];
      if (is_fluid(P.phase[r]) &&
          (fluid_row < 0 ||
           pins_before(height(P.x[r]), P.id[r], height(P.x[fluid_row]), P.id[fluid_row])))
        fluid_row = r;
      for (CsrMatrix::InnerIterator it(I.A, r); it; ++it)
        if (component[it.col()] < 0 && I.index[it.col()] >= 0) { // not through held walls
          component[it.col()] = seed;
          stack.push_back(static_cast<int>(it.col()));
        }
    }
    if (!anchored && fluid_row >= 0) {
      P.pressure_condition[fluid_row] = PressureCondition::Island;
      pinned_from[seed] = 1;
      pinned = true;
    }
  }
  for (int r = 0; r < rows; ++r)
    I.in_island[r] = component[r] >= 0 && pinned_from[component[r]];
  return pinned;
}

template <int D>
bool PressurePoisson<D>::pin_islands_over_ranks(Particles<D>& P) {
  auto& I = *impl_;
  const auto& R = *ranks_;
  const int rows = static_cast<int>(I.b.size()), owned = static_cast<int>(R.owned());
  constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  // The components among the owned rows (not through held walls), found once, with the ghost rows
  // each touches; a ghost may touch several (their link is on its owner's rank).
  std::vector<int> component(rows, -1), stack;
  std::vector<std::pair<int, int>> touches; // (component, ghost row)
  std::vector<std::uint32_t> fluid;         // of each component: its candidate pin's id,
  std::vector<double> top;                  // that particle's height
  std::vector<std::uint8_t> anchored;       // and whether a free surface anchors it
  const auto take = [&](int k, double h, std::uint32_t id) {
    const bool better = fluid[k] == none || pins_before(h, id, top[k], fluid[k]);
    if (better) fluid[k] = id, top[k] = h;
    return better;
  };
  for (int seed = 0; seed < owned; ++seed) {
    if (component[seed] >= 0 || I.index[seed] < 0) continue;
    const int k = static_cast<int>(fluid.size());
    fluid.push_back(none), top.push_back(0.0), anchored.push_back(0);
    component[seed] = k;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const int r = stack.back();
      stack.pop_back();
      if (is_fluid(P.phase[r])) take(k, height(P.x[r]), P.id[r]);
      anchored[k] |= I.anchored[r];
      for (CsrMatrix::InnerIterator it(I.A, r); it; ++it) {
        const int j = static_cast<int>(it.col());
        if (I.index[j] < 0 || component[j] == k) continue;
        if (j >= owned) {
          component[j] = k; // marks the touch once for this component
          touches.emplace_back(k, j);
        } else if (component[j] < 0) {
          component[j] = k;
          stack.push_back(j);
        }
      }
    }
  }
  // An island may span ranks: its components exchange their values through the ghost rows they
  // touch until no value changes on any rank.
  std::vector<std::uint32_t> row_fluid(rows, none);
  std::vector<double> row_top(rows, 0.0);
  std::vector<std::uint8_t> row_anchored(rows, 0);
  for (bool changed = true; changed;) {
    for (int r = 0; r < owned; ++r)
      if (I.index[r] >= 0) {
        const int k = component[r];
        row_fluid[r] = fluid[k], row_top[r] = top[k], row_anchored[r] = anchored[k];
      }
    R.share(row_fluid), R.share(row_top), R.share(row_anchored);
    changed = false;
    for (const auto& [k, j] : touches) {
      if (row_fluid[j] != none && take(k, row_top[j], row_fluid[j])) changed = true;
      if (row_anchored[j] > anchored[k]) anchored[k] = 1, changed = true;
    }
    changed = R.any(changed);
  }
  bool pinned = false;
  for (int r = 0; r < owned; ++r) {
    if (I.index[r] < 0) continue;
    I.in_island[r] = !anchored[component[r]] && fluid[component[r]] != none;
    if (I.in_island[r] && fluid[component[r]] == P.id[r]) {
      P.pressure_condition[r] = PressureCondition::Island;
      pinned = true;
    }
  }
  R.share(P.pressure_condition), R.share(I.in_island);
  return R.any(pinned);
}

template <int D>
Solution PressurePoisson<D>::solve_over_ranks(SparseSolver& solver, double tolerance) {
  auto& I = *impl_;
  const auto& R = *ranks_;
  const int owned = static_cast<int>(R.owned());
  if (I.matrix_change) {
    // The owned rows, their columns in the global numbering.
    const int nnz = I.A.outerIndexPtr()[owned];
    I.owned_rows.resize(owned, static_cast<int>(R.total()));
    I.owned_rows.resizeNonZeros(nnz);
    std::copy(I.A.outerIndexPtr(), I.A.outerIndexPtr() + owned + 1, I.owned_rows.outerIndexPtr());
    for (int k = 0; k < nnz; ++k) {
      I.owned_rows.innerIndexPtr()[k] = static_cast<int>(R.global_number(I.A.innerIndexPtr()[k]));
      I.owned_rows.valuePtr()[k] = I.A.valuePtr()[k];
    }
    solver.set_matrix(I.owned_rows, *I.matrix_change);
  }
  Eigen::VectorXd x = I.p.head(owned);
  const Solution s = solver.solve(I.b.head(owned), x, tolerance, I.reference);
  I.p.head(owned) = x;
  R.share(I.p.data());
  return s;
}

template <int D>
void PressurePoisson<D>::solve_system(Particles<D>& P, PressureStats& st, double tolerance) {
  auto& I = *impl_;
  const auto t1 = std::chrono::steady_clock::now();
  if (I.b.size() > 0 || ranks_) { // over ranks each takes part, with rows or without
    SparseSolver& solver = I.closed ? *I.closed_solver : *I.solver;
    if (I.matrix_change && !ranks_) solver.set_matrix(I.A, *I.matrix_change);
    const Solution s = ranks_ ? solve_over_ranks(solver, tolerance)
                              : solver.solve(I.b, I.p, tolerance, I.reference);
    I.matrix_change.reset();
    st.iterations += s.iterations;
    st.amg_setups += s.setups;
    st.matrix_products += s.matrix_products;
    st.residual = s.residual;
    st.converged = s.converged;
  }
  I.have_solution = true;
  st.solve_seconds += seconds_since(t1);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < P.size(); ++i)
    P.p[i] = I.solution(i);
  if (!I.closed && settings_.clamp_negative) {
    const bool keep = suction_ && suction_->size() == P.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < P.size(); ++i)
      if (is_fluid(P.phase[i]) && !(keep && (*suction_)[i]) && !I.in_island[i])
        P.p[i] = std::max(0.0, P.p[i]);
  }
}

template <int D>
void PressurePoisson<D>::save(StateWriter& w) const {
  const auto& I = *impl_;
  w.section("pressure");
  // Over several ranks each rank's rows are numbered anew by the restart's partition: the last
  // solution and the AMG hierarchy do not carry over.
  w.value<std::uint8_t>(I.have_solution && !ranks_);
  if (!I.have_solution || ranks_) return;
  w.array(std::vector<double>(I.p.data(), I.p.data() + I.p.size()));
  I.solver->save(w);
}

template <int D>
void PressurePoisson<D>::restore(StateReader& r, const std::vector<std::uint32_t>& ids) {
  auto& I = *impl_;
  r.expect("pressure");
  I.have_solution = r.value<std::uint8_t>() != 0;
  I.solver->renumbered();
  I.ids = ids;
  if (!I.have_solution) return;
  std::vector<double> p;
  if (ranks_) { // a one-rank run's: read past it (save())
    r.array(p);
    I.solver->restore(r, static_cast<Eigen::Index>(p.size()));
    I.have_solution = false;
    return;
  }
  r.array(p); // a row for each particle but the dormant walls
  if (p.size() > ids.size())
    throw StateError(r.fmt("the last PPE solution has more rows than the scene has particles"));
  I.p = Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<Eigen::Index>(p.size()));
  I.solver->restore(r, static_cast<Eigen::Index>(p.size()));
}

template class PressurePoisson<2>;
template class PressurePoisson<3>;

} // namespace isph
