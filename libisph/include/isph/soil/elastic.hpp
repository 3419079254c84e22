#pragma once
/// \file elastic.hpp
/// Soil as a Hooke elastic solid (Section 2.2.3 and 3.3, Eq. 24-26, 35-40), in the total
/// Lagrangian form: the kernel, the neighbours and the kernel gradients belong to the initial
/// configuration, and the deformation gradient F is measured from the current positions.
/// St Venant-Kirchhoff: Hooke's law (Eq. 24-25) on the Green strain, objective under the large
/// rotations for which the paper adds the Jaumann terms. Why not the paper's updated-Lagrangian
/// form: docs/method.md, "Elastic soil".
#include "isph/bodies/coupling.hpp"
#include "isph/core/config.hpp"
#include "isph/core/domain.hpp"
#include "isph/core/kernel.hpp"
#include "isph/core/particles.hpp"
#include "isph/core/sph.hpp"
#include "isph/core/state_archive.hpp"
#include <vector>

namespace isph {

/// The elastic soil's material: Hooke's moduli and the artificial viscosity (config.hpp) and the
/// rest density.
struct ElasticMaterial {
  Elasticity law;
  double density = 1540.0; ///< rest density [kg/m^3]

  double bulk_modulus() const { return law.bulk_modulus(); }
  double shear_modulus() const { return law.shear_modulus(); }
  /// C = sqrt(K / rho0), the sound speed of the artificial viscosity (Eq. 40).
  double sound_speed() const { return std::sqrt(bulk_modulus() / density); }
  /// The P-wave speed sqrt((K + 4G/3) / rho0), the fastest signal, which limits the sub-step.
  double wave_speed() const {
    return std::sqrt((bulk_modulus() + 4.0 * shear_modulus() / 3.0) / density);
  }
};

/// Second Piola-Kirchhoff stress of Hooke's law on the Green strain (St Venant-Kirchhoff), plane
/// strain in 2D: S = lambda tr(E) I + 2 G E, E = (F^T F - I) / 2, lambda = K - 2G/3.
template <int D>
Mat<D> hooke_pk2(const ElasticMaterial& mat, const Mat<D>& F);

/// The elastic soil (phase ElasticSoil) and the wall particles within its kernel support, which
/// clamp it (they keep their places and take part in its deformation gradient and forces, so the
/// soil sticks to the walls it was seeded on). Keeps its own compact arrays and reference neighbour
/// lists, addressed by permanent particle id, so that the store's reordering does not matter.
template <int D>
class ElasticSolid final : public CoupledPartner<D> {
public:
  ElasticSolid() = default;
  /// Takes the particles of phase ElasticSoil in `P` as the initial (stress-free) configuration.
  ElasticSolid(const Particles<D>& P, const Kernel& kernel, const Domain<D>& domain,
               const ElasticMaterial& mat);

  /// The particles of phase ElasticSoil among the first `owned` of `P` and the walls among them
  /// within `support` of one of the solid's particles in `P` (its clamp): over several ranks a
  /// rank's share of the solid, which everyones() gathers to build it on every rank.
  static Particles<D> members(const Particles<D>& P, std::size_t owned, const Domain<D>& domain,
                              double support);

  /// Over several ranks (docs/parallel.md): every rank holds and advances the whole solid (its
  /// particles in the store are this rank's owned ones and ghosts), the loads on it are set by
  /// the ranks that own its particles. The caller keeps `ranks` alive; null: one rank.
  void distribute(const Ranks* ranks) { ranks_ = ranks; }

  bool empty() const { return ids_.empty(); }
  /// Number of solid particles, the clamping walls excluded.
  std::size_t solid_count() const { return solid_count_; }
  const ElasticMaterial& material() const { return mat_; }

  /// Advances the solid by dt in explicit sub-steps of at most 0.2 h / (c_p + max |v|) (method.md),
  /// each a leapfrog kick and drift: v += dt_s (div_0 P / rho0 + g), x += dt_s v.
  /// Reads x and v from `P`, writes back x, v, the Cauchy stress and the density rho0 / det F.
  /// Returns the number of sub-steps.
  int advance(Particles<D>& P, const Vec<D>& gravity, double dt);

  /// advance() for a solid coupled to the water (couple_to_water): predict() runs the sub-steps
  /// from x_n, v_n on the solid's own copy (the store keeps x_n, v_n) under gravity and the last
  /// load; respond() runs them again from x_n, v_n with the load force / m held over the step;
  /// velocity() writes the solid's current end-of-step velocity into the store-indexed `v`;
  /// commit() writes the solid to the store. slots(): the store's ElasticSoil particles.
  std::vector<std::size_t> slots(const Particles<D>& P) const override;
  int predict(const Particles<D>& P, const Vec<D>& gravity, double dt) override;
  int respond(const Particles<D>& P, const Vec<D>& gravity, const std::vector<Vec<D>>& force,
              double dt) override;
  void velocity(std::vector<Vec<D>>& v) const override;
  void commit(Particles<D>& P) const override;
  /// Starts the solid in equilibrium with gravity and what lies on it (the K0 procedure of
  /// geotechnical codes): the vertical stress at each solid particle is minus the weight per unit
  /// area of the water and solid in its column above it (half its own included), the horizontal
  /// K0 = nu / (1 - nu) times it (no lateral strain). Exact for horizontal layers; elsewhere the
  /// remainder relaxes dynamically. Without it a layer loaded at t = 0 rings at an acceleration
  /// pi^2 q / (4 rho_s Hs), above g for any load q > 0.4 rho_s g Hs, and tears from the water.
  /// `load` (store-indexed, empty for none) is a further force per unit mass on each solid
  /// particle, such as the water's pressure on it at rest, carried the same way (and the first
  /// guess of predict()); any fluid's weight counts only through it.
  void prestress_geostatic(const Particles<D>& P, const Vec<D>& gravity, double dx,
                           const std::vector<Vec<D>>& load);

  /// What changes as the solid moves (positions, velocities, the last load) for a checkpoint;
  /// restore() into a solid built from the same scene (its reference configuration).
  void save(StateWriter& w) const override;
  void restore(StateReader& r) override;

  /// The sub-step limit at the current velocities.
  double time_step() const;

  /// The deformation gradient of compact particle k (for tests): F = sum_j V0_j (x_j - x_k) (x)
  /// grad0 W_kj B_k, B_k the kernel-gradient correction of the initial configuration.
  Mat<D> deformation_gradient(std::size_t k) const;

private:
  /// Reads x and v of the solid's particles the store holds (all but on several ranks).
  void gather(const Particles<D>& P);
  /// load_[k] = load_at(slot) for the solid's particles this rank owns and, over several ranks,
  /// the others' from their owners (a sum over the ranks with one term not zero, so exact).
  template <class F>
  void set_load(const Particles<D>& P, F&& load_at);
  /// The store's owned slots (all on one rank).
  std::size_t owned(const Particles<D>& P) const;
  void scatter(Particles<D>& P) const;
  void acceleration(const Vec<D>& gravity, std::vector<Vec<D>>& acc) const;
  /// Sub-steps over dt with an extra acceleration per solid slot (`extra` empty: none).
  int substeps(const Vec<D>& gravity, double dt, const std::vector<Vec<D>>& extra);

  ElasticMaterial mat_;
  Kernel kernel_{KernelType::Quintic, D, 1.0};
  Domain<D> domain_;
  std::size_t solid_count_ = 0;           ///< compact slots [0, solid_count_) move; the rest clamp
  std::vector<std::uint32_t> ids_;        ///< permanent id of each compact slot
  std::vector<Vec<D>> x_, v_;             ///< current position and velocity
  std::vector<Vec<D>> x_start_, v_start_; ///< the solid's x_n, v_n, kept by predict()
  std::vector<Vec<D>> load_;        ///< the last load of respond() [m/s^2], predict()'s first guess
  std::vector<double> V0_;          ///< initial volume m / rho0
  std::vector<Mat<D>> B_;           ///< kernel-gradient correction of the initial configuration
  std::vector<Mat<D>> S0_;          ///< initial stress (second Piola-Kirchhoff, geostatic)
  std::vector<std::size_t> offset_; ///< CSR of the reference neighbours
  std::vector<std::uint32_t> nbr_;  ///< compact index of each reference neighbour
  std::vector<Vec<D>> grad0_;       ///< grad_k W_kj in the initial configuration
  std::vector<std::uint32_t> slot_of_id_; ///< the store's slot of each id, refreshed per gather
  const Ranks* ranks_ = nullptr;
};

} // namespace isph
