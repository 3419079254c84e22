#pragma once
/// \file prescribed_bodies.hpp
/// Walls and structures that move as they are told (core/prescribed_motion.hpp): a wavemaker's
/// paddle, a tank moved as a whole. For the water they are moving walls: the projection sees
/// their velocity at the end of the step (velocity()), so that the wall rows stop the water's
/// normal motion relative to the wall as it will be, and the step ends with them placed where the
/// motion has them (place()).
#include "isph/core/domain.hpp"
#include "isph/core/particles.hpp"
#include "isph/core/prescribed_motion.hpp"
#include "isph/core/types.hpp"
#include <optional>
#include <string>
#include <vector>

namespace isph {

template <int D>
class PrescribedBodies {
public:
  PrescribedBodies() = default;
  /// The boundary particles (walls and structures) of each motion's body, where `P` holds them at
  /// t = 0.
  PrescribedBodies(const Particles<D>& P, const std::vector<PrescribedMotion>& motions);

  bool empty() const { return bodies_.empty(); }
  /// True when scene body `body` moves by a prescribed motion.
  bool carries(int body) const;
  /// Finds the bodies' particles in the store (after a renumbering or a removal).
  void locate(const Particles<D>& P);
  /// Sets v[i] of the bodies' particles to their velocity at time t.
  void velocity(double t, std::vector<Vec<D>>& v) const;
  /// Puts the bodies' particles where their motion has them at time t, at its velocity.
  void place(Particles<D>& P, double t) const;
  /// The first time in [0, end] (sampled 2000 times and at every table row) at which a corner of
  /// a body's initial bounding box, moved with it, lies outside `domain`'s non-periodic bounds,
  /// with the body's index into the motions and the corner; none if the bodies stay inside.
  struct Exit {
    double time;
    int body;
    Vec<D> where;
  };
  std::optional<Exit> first_exit(const Domain<D>& domain, double end) const;
  /// The fastest a corner of a body's initial bounding box moves over [0, end] (sampled as
  /// first_exit(); a rigid motion's fastest point of a box is a corner) [m/s].
  double fastest(double end) const;

private:
  struct Body {
    PrescribedMotion motion;
    std::vector<std::uint32_t> ids;
    std::vector<Vec<D>> x0;
    Vec<D> lo, hi; ///< the initial bounding box
  };
  /// The times first_exit() and fastest() look at: 2000 over [0, end] and the tables' ends.
  std::vector<double> sample_times(double end) const;
  /// Calls f(t, body, x, v) for each corner of each body's initial bounding box, moved, at each
  /// sample time, until f returns false.
  template <class F>
  void for_each_corner(double end, F&& f) const;
  /// Position and velocity at time t of the particle seeded at x0 on body b.
  void pose(const Body& b, const Vec<D>& x0, double t, Vec<D>& x, Vec<D>& v) const;

  std::vector<Body> bodies_;
  std::vector<std::uint32_t> slot_of_id_;
};

} // namespace isph
