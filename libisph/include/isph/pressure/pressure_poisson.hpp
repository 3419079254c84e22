#pragma once
/// \file pressure_poisson.hpp
/// Assembly and solution of the pressure Poisson equation (Eq. 18) with its wall condition.
#include "isph/core/config.hpp"
#include "isph/core/sph.hpp"
#include "isph/core/state_archive.hpp"
#include <Eigen/SparseCore>
#include <memory>

namespace isph {

class Ranks;

struct Solution;
class SparseSolver;

struct PressureStats {
  int unknowns = 0;
  int iterations = 0;
  int solves = 0;     ///< systems solved (more than one when the walls' active set changed)
  int amg_setups = 0; ///< AMG hierarchies built (the others reused an earlier one)
  /// Products with the system matrix, or their cost in the AMG-CG (its V-cycles counted in fine
  /// matrix products: AmgCg::products_per_iteration), the true-residual checks included.
  double matrix_products = 0.0;
  /// The density change a step the solve leaves: dt^2 |b - A p| / sqrt(unknowns) (RMS).
  double residual = 0.0;
  /// The last system's verdict: its residual is finite and, for the iterative solvers, within 10
  /// times its tolerance (CG's recursive residual may stop a little above the true one's target).
  bool converged = true;
  double assemble_seconds = 0.0;
  double solve_seconds = 0.0;
  bool active_set_changed = false; ///< walls were held at p = 0 or released during the solve
};

/// What a solve may do to the walls held at p = 0 (PressurePoisson::solve).
enum class ActiveSet {
  Update, ///< release walls whose pressure turned positive, then hold those that turn negative
  Keep,   ///< leave the set as it is (the coupling's last iterations end with one system)
};

/// Solves, at the step's positions x_n (not the predicted x*: docs/method.md),
///   div((1/rho) grad p)_i = div(v*)_i / dt + gamma (rho0 - rho_i) / (rho0 dt^2)   (Eq. 18)
/// for every fluid particle not on the free surface (free-surface particles: p = 0, Dirichlet).
/// Wall particles are unknowns too; their row is the projection's Neumann condition: along the
/// wall normal the pressure gradient must bring the predicted velocity back to the wall's,
/// (grad p / rho) . n = (v*_f - v_w) . n / dt; along the wall it balances the predictor's
/// acceleration. The normal n of the pair (w, f) is that of the boundary as fluid particle f
/// sees it (from its boundary neighbours), not the wall's view of where the water is. Written as a
/// pressure extrapolation from the fluid (the form of Adami et al. 2012, whose hydrostatic p_w =
/// p_f + rho g . (x_w - x_f) it is at rest):
///   sum_f c_wf (p_w - p_f) = sum_f c_wf (grad p)_wall . (x_w - x_f),
/// weighted by the same coefficients c_ij as the fluid rows, which makes the whole matrix
/// symmetric positive definite: CG and CHOLMOD apply. Walls above the water line are held at
/// p = 0 (an active set: PressureCondition::DryWall) rather than sucking the fluid. Pressures of
/// particles outside the system are set to 0. The previous pressure is the initial guess of the
/// iterative solvers.
template <int D>
class PressurePoisson {
public:
  explicit PressurePoisson(const PressureSettings& s);
  ~PressurePoisson();

  PressureStats solve(const SphContext<D>& c, const std::vector<Vec<D>>& v_star, double dt,
                      ActiveSet mode = ActiveSet::Update);
  /// The fluid particles (store-indexed, nonzero) whose negative pressure is kept when
  /// pressure.clamp_negative clamps the others; null or empty: none. The caller keeps it alive
  /// and current.
  void keep_suction(const std::vector<std::uint8_t>* where) { suction_ = where; }
  /// The density change a step at which the iterative solvers stop, in place of
  /// pressure.density_error (the coupled projection's tighter one: Simulation).
  void set_density_error(double eta) { settings_.density_error = eta; }
  /// The body acceleration, whose direction is down for the pin of water cut off from every free
  /// surface (pin_islands).
  void set_gravity(const Vec<D>& g) { gravity_ = g; }
  /// Over several ranks (docs/parallel.md): the store is `ranks`' owned particles and ghosts; the
  /// system's rows are the owned particles', numbered globally, solved over all ranks. The caller
  /// keeps it alive; null (the default): one rank.
  void distribute(const Ranks* ranks);
  /// What carries over from one solve to the next (the last unclamped solution, the next warm
  /// start; the matrix the AMG hierarchy was built from, so that a restored run rebuilds the very
  /// same hierarchy), for a checkpoint. restore() takes the particle ids of the store order saved.
  void save(StateWriter& w) const;
  void restore(StateReader& r, const std::vector<std::uint32_t>& ids);

private:
  /// Assembles the system: its pattern (every row that can couple this step), then every row.
  void assemble(const SphContext<D>& c, const std::vector<Vec<D>>& v_star,
                const std::vector<Vec<D>>& v_ext, const std::vector<std::uint8_t>& faces_fluid,
                double dt, PressureStats& st);
  /// Assembles again, in the same pattern, the rows of the walls `changed` (held or released)
  /// and of the fluid beside them.
  void reassemble_rows(const SphContext<D>& c, const std::vector<Vec<D>>& v_star,
                       const std::vector<Vec<D>>& v_ext,
                       const std::vector<std::uint8_t>& faces_fluid,
                       const std::vector<std::uint8_t>& changed, double dt, PressureStats& st);
  /// Row r of A, b and the warm start, in the pattern assemble() laid out.
  void fill_row(const SphContext<D>& c, const std::vector<Vec<D>>& v_star,
                const std::vector<Vec<D>>& v_ext, double dt, int r);
  /// The rows held at p = 0 at the mean diagonal, the closed-domain test and projection.
  void finish_assembly(const Particles<D>& P, const std::vector<std::uint8_t>& faces_fluid,
                       double dt, PressureStats& st);
  /// One update of the walls held at p = 0 from the pressure just solved: holds the walls at the
  /// water line whose pressure is negative and, with `release`, releases held walls whose
  /// extrapolated pressure is clearly positive. Marks the walls that changed in `changed`;
  /// returns whether any did.
  bool update_held_walls(const SphContext<D>& c, const std::vector<Vec<D>>& v_star,
                         const std::vector<std::uint8_t>& faces_fluid, double dt, bool release,
                         std::vector<std::uint8_t>& changed);
  /// Water cut off from every free surface (trapped between a structure and the floor, say) makes
  /// an island of the system with only Neumann conditions: singular, and its right-hand side in
  /// general inconsistent, which breaks the solvers. Each such island's highest fluid particle
  /// (against gravity; of equal heights, the smallest id, so that the island's pressure is the
  /// same on any rank count) is set to p = 0 (as a free surface), as the global closed-domain case
  /// fixes the mean. Pinned at its top, the island's hydrostatic pressure is nowhere negative;
  /// and its fluid is left out of pressure.clamp_negative, since sealed water has no surface to
  /// part from and its pressure is relative to the pin (docs/method.md, "Rules beside free
  /// bodies"). Returns whether it pinned any (the system must then be assembled again).
  bool pin_islands(Particles<D>& P);
  /// pin_islands() over several ranks: an island may span them, so the components within each
  /// rank (found once) exchange their candidate for the pin and whether they are anchored through
  /// the ghost rows they touch until nothing changes on any rank.
  bool pin_islands_over_ranks(Particles<D>& P);
  /// The height of x against gravity (the potential -g . x; 0 without gravity).
  double height(const Vec<D>& x) const { return -gravity_.dot(x); }
  /// solve_system()'s solve over several ranks: the owned rows, their columns in the global
  /// numbering, by `solver` (made over the ranks' communicator); the ghosts' pressures from their
  /// owners.
  Solution solve_over_ranks(SparseSolver& solver, double tolerance);
  /// Solves the assembled system until the density change it leaves is below `tolerance` (the
  /// iterative solvers; from the last solution) and scatters the pressures (0 off the system) to
  /// the particles.
  void solve_system(Particles<D>& P, PressureStats& st, double tolerance);
  struct Impl;
  PressureSettings settings_;
  const std::vector<std::uint8_t>* suction_ = nullptr;
  const Ranks* ranks_ = nullptr;
  Vec<D> gravity_ = Vec<D>::Zero();
  std::unique_ptr<Impl> impl_;
};

} // namespace isph
