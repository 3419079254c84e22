#pragma once
/// \file sph.hpp
/// The SPH context every model works on (particles, neighbours, kernel, domain) and the pair
/// loop they share, so that no model repeats the neighbour traversal.
#include "isph/core/domain.hpp"
#include "isph/core/kernel.hpp"
#include "isph/core/neighbours.hpp"
#include "isph/core/particles.hpp"
#include <cmath>

namespace isph {

/// What a pair visit sees: the neighbour j, r_ij = x_i - x_j (minimum image), |r_ij|, W_ij and
/// dW/dr / r (so that grad_i W_ij = rij * F).
template <int D>
struct Pair {
  std::uint32_t j;
  Vec<D> rij;
  double r;
  double W;
  double F;
  Vec<D> gradW() const { return rij * F; }
};

template <int D>
struct MaterialInterface;

template <int D>
struct SphContext {
  Particles<D>& particles;
  const NeighbourList<D>& neighbours;
  const Kernel& kernel;
  const Domain<D>& domain;
  /// sum_j V_j W_ij of a particle inside a perfect lattice of the initial spacing: 1 up to the
  /// lattice's quadrature error (about 1e-3 for the quintic at h = dx). Densities and kernel sums
  /// are divided by it, so that the undisturbed lattice has exactly the rest density and the
  /// density-invariance term of the PPE does not push against the lattice itself.
  double full_support_sum = 1.0;
  /// Where the water-soil interface lies (material_interface.hpp); null for one fluid material.
  const MaterialInterface<D>* interface = nullptr;

  /// Calls f(pair) for every neighbour j of i within the kernel support (the lists, built with
  /// the kernel, hold exactly those with their kernel values, for the current positions).
  template <class F>
  void for_each_pair(std::size_t i, F&& f) const {
    const Vec<D>& xi = particles.x[i];
    for (std::size_t k = neighbours.offset(i), end = neighbours.offset(i + 1); k < end; ++k) {
      const std::uint32_t j = neighbours.neighbour(k);
      f(Pair<D>{j, domain.separation(xi, particles.x[j]), neighbours.distance(k),
                neighbours.weight(k), neighbours.gradient_factor(k)});
    }
  }

  /// A wall particle above the water line (held at p = 0 by the pressure solver): absent for the
  /// pressure (PPE, pressure gradient, density and free-surface tests), present for viscosity.
  bool dry_wall(std::size_t j) const {
    return particles.pressure_condition[j] == PressureCondition::DryWall;
  }

  /// Calls f(pair) for every neighbour j of i within the support that takes part in the pressure.
  template <class F>
  void for_each_wet_pair(std::size_t i, F&& f) const {
    for_each_pair(i, [&](const Pair<D>& q) {
      if (!dry_wall(q.j)) f(q);
    });
  }

  /// Shepard average sum_f W_wf f_f / sum_f W_wf of a field over the fluid neighbours of w; false
  /// (out untouched) when w has none.
  template <class T>
  bool fluid_average(std::size_t w, const std::vector<T>& f, T& out) const {
    T sum = f[w] * 0.0;
    double weight = 0.0;
    for_each_pair(w, [&](const Pair<D>& q) {
      if (!is_fluid(particles.phase[q.j])) return;
      sum += q.W * f[q.j];
      weight += q.W;
    });
    if (weight > 0.0) out = sum / weight;
    return weight > 0.0;
  }

  /// Rest volume m / rho0 of particle j: the operators use rest volumes, so that wall particles
  /// (whose kernel sums are truncated) and fluid particles are weighted alike.
  double volume(std::size_t j) const { return particles.m[j] / particles.rho0[j]; }
};

} // namespace isph
