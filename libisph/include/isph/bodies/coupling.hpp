#pragma once
/// \file coupling.hpp
/// The coupling of the water's projection with what moves with it (the elastic soil, the free
/// structures) within a step: they are moving walls of the PPE, loaded by the water, and the wall
/// velocity the PPE sees is iterated until it agrees with what they do under that load.
#include "isph/core/config.hpp"
#include "isph/core/particles.hpp"
#include "isph/core/state_archive.hpp"
#include "isph/core/types.hpp"
#include <functional>
#include <vector>

namespace isph {

class Ranks;

/// What the water's projection is coupled to each step: particles of the store that the water
/// sees as moving walls, moved by their own dynamics under the water's load.
template <int D>
class CoupledPartner {
public:
  virtual ~CoupledPartner() = default;
  /// The store slots of the particles the water sees moving, as of the last predict().
  virtual std::vector<std::size_t> slots(const Particles<D>& P) const = 0;
  /// Moves from x_n, v_n (the store's, which it keeps) over dt under gravity and the last load;
  /// returns the sub-steps it took.
  virtual int predict(const Particles<D>& P, const Vec<D>& gravity, double dt) = 0;
  /// Moves again from x_n, v_n with the load `force` on its particles (store-indexed, [N, or N/m
  /// in 2D]) held over the step; returns the sub-steps it took.
  virtual int respond(const Particles<D>& P, const Vec<D>& gravity,
                      const std::vector<Vec<D>>& force, double dt) = 0;
  /// Writes its particles' end-of-step velocities into the store-indexed `v`.
  virtual void velocity(std::vector<Vec<D>>& v) const = 0;
  /// Writes its particles' end-of-step positions and velocities to the store.
  virtual void commit(Particles<D>& P) const = 0;
  /// What changes as it moves, for a checkpoint; restore() into a partner built from the same
  /// scene.
  virtual void save(StateWriter& w) const = 0;
  virtual void restore(StateReader& r) = 0;
};

struct CouplingStats {
  int iterations = 0;    ///< projections
  double residual = 0.0; ///< the last velocity mismatch, max over particles [m/s]
  int substeps = 0;      ///< the partners' sub-steps, all iterations
};

/// The water's projection with the partners' particles (store slots `moving`) as walls moving
/// at their velocities in v_star; fills `force` at those slots with the load on them. Returns
/// whether the walls held at p = 0 changed (which restarts the quasi-Newton history).
/// `iteration` counts from 0.
template <int D>
using CoupledProjection = std::function<bool(int iteration, const std::vector<std::size_t>& moving,
                                             std::vector<Vec<D>>& force)>;

/// Iterates the projection and the partners' response to its load until the velocity the
/// projection sees and the one they answer with agree within `tolerance` [m/s], or for
/// s.max_iterations projections, with interface quasi-Newton steps (IQN-ILS, Degroote et al.
/// 2009, from the last s.history iterates; the first one relaxed by s.relaxation): the water's
/// added mass, many times the soil's mass that a load reaches within a step (rho_s c_p dt per
/// unit area), makes a single exchange per step unstable and plain (even Aitken-relaxed)
/// iteration diverge or crawl. Leaves the partners' velocities in v_star at their slots and the
/// partners at the last response (not committed). Over several ranks (`ranks`, else null) the
/// partners' slots are the owned ones, the mismatch is the largest over the ranks and the
/// quasi-Newton least squares are solved on every rank from every rank's iterates.
template <int D>
CouplingStats couple_to_water(const std::vector<CoupledPartner<D>*>& partners,
                              const Particles<D>& P, const Vec<D>& gravity, double dt,
                              const CouplingSettings& s, double tolerance,
                              std::vector<Vec<D>>& v_star, const CoupledProjection<D>& project,
                              const Ranks* ranks = nullptr);

} // namespace isph
