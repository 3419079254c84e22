#pragma once
/// \file rigid.hpp
/// Rigid structures free in translation and rotation (seed paper Section 4.2; 3 degrees of
/// freedom in 2D, 6 in 3D), made of the particles they were seeded as. For the water they are
/// moving walls; the water's pressure loads them particle by particle, and the load is summed to
/// a force and a torque about the centre of mass. Coupled to the water each step like the elastic
/// soil (couple_to_water): locate() finds their particles, predict() moves them from x_n under
/// gravity and their last load, respond() again under a given load, velocity() gives the particle
/// velocities V + omega x r the projection sees, commit() writes them to the store.
#include "isph/bodies/coupling.hpp"
#include "isph/core/particles.hpp"
#include "isph/core/state_archive.hpp"
#include "isph/core/types.hpp"
#include <vector>

namespace isph {

class Ranks;

template <int D>
class RigidBodies final : public CoupledPartner<D> {
public:
  RigidBodies() = default;
  /// The structure particles of the scene bodies `free` (indices as in Particles::body), each
  /// body of the given density with particles of volume dx^D. `P` holds every particle of the
  /// bodies (over several ranks: everyones()).
  RigidBodies(const Particles<D>& P, const std::vector<int>& free, double density, double dx);

  /// Over several ranks (docs/parallel.md): every rank holds every body's motion, its own
  /// particles of them are the store's owned ones, and the loads and drags are summed over the
  /// ranks. The caller keeps `ranks` alive; null: one rank.
  void distribute(const Ranks* ranks) { ranks_ = ranks; }
  const Ranks* ranks() const { return ranks_; }

  bool empty() const { return bodies_.empty(); }
  std::size_t count() const { return bodies_.size(); }
  /// Centre of mass [m], velocity [m/s] and (2D) rotation angle [rad] of body b.
  const Vec<D>& centre(std::size_t b) const { return bodies_[b].c; }
  const Vec<D>& linear_velocity(std::size_t b) const { return bodies_[b].V; }
  double mass(std::size_t b) const { return bodies_[b].mass; }
  /// The rotation from the body's initial orientation.
  const Mat<D>& rotation(std::size_t b) const { return bodies_[b].R; }

  /// Finds the bodies' particles in the store (after a renumbering; over several ranks, those
  /// this rank holds, owned or ghost); called once a step before the others.
  void locate(const Particles<D>& P);
  /// The body of store slot i, or -1 (as of the last locate()).
  int body_of(std::size_t i) const { return body_of_slot_.empty() ? -1 : body_of_slot_[i]; }

  /// The fluid's viscous drag on each particle, -d f / d v [kg/s, or kg/(m s) in 2D]
  /// (store-indexed, as of locate()): summed to a translational and a rotational coefficient per
  /// body, with which each step takes the viscous force implicitly in the body's velocity,
  /// m (V' - V) = dt (F - C (V' - V)).
  void set_drag(const std::vector<double>& drag);

  /// predict() and respond() take no sub-steps (they return 0); neither reads the store.
  int predict(const Particles<D>& P, const Vec<D>& gravity, double dt) override;
  int respond(const Particles<D>& P, const Vec<D>& gravity, const std::vector<Vec<D>>& force,
              double dt) override;
  void velocity(std::vector<Vec<D>>& v) const override;
  /// The store slots of the bodies' particles this rank owns, as of the last locate().
  std::vector<std::size_t> slots(const Particles<D>& P) const override;
  void commit(Particles<D>& P) const override;

  /// The bodies' motion (pose, velocities, last load, drag) for a checkpoint; restore() into
  /// bodies built from the same scene.
  void save(StateWriter& w) const override;
  void restore(StateReader& r) override;

private:
  /// 2D: the rotation is an angle and the inertia a scalar (its (0, 0) entry); 3D: a matrix.
  struct Body {
    std::vector<std::uint32_t> ids; ///< permanent particle ids
    std::vector<Vec<D>> r0;         ///< particle offsets from the centre, body frame
    double mass = 0.0;
    Mat<D> inertia = Mat<D>::Zero(); ///< about the centre, body frame (2D: I in (0, 0))
    Vec<D> c = Vec<D>::Zero(), V = Vec<D>::Zero();
    Mat<D> R = Mat<D>::Identity();
    Vec<D> omega = Vec<D>::Zero();                          ///< 2D: omega in component 0
    Vec<D> force = Vec<D>::Zero(), torque = Vec<D>::Zero(); ///< the last load
    double drag = 0.0, spin_drag = 0.0;                     ///< set_drag(): sum c, sum c |r|^2
  };
  /// Calls f on each of a body's members that change as it moves (save(), restore()).
  template <class B, class F>
  static void for_each_motion(B& b, F&& f) {
    f(b.c), f(b.V), f(b.R), f(b.omega), f(b.force), f(b.torque), f(b.drag), f(b.spin_drag);
  }
  void advance(Body& b, const Vec<D>& gravity, double dt) const;
  /// Sums per-body values over the ranks (nothing on one rank): `values` holds `per_body` of them
  /// for each body in turn.
  void sum_over_ranks(std::vector<double>& values) const;
  Vec<D> particle_velocity(const Body& b, const Vec<D>& r) const;

  std::vector<Body> bodies_, start_;
  std::vector<std::uint32_t> slot_of_id_; ///< the store's slot of each id, refreshed by locate()
  std::vector<int> body_of_slot_;
  std::size_t owned_ = 0; ///< the store's owned slots, as of locate()
  const Ranks* ranks_ = nullptr;
};

} // namespace isph
