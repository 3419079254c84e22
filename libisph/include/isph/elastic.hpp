#pragma once
/// \file elastic.hpp
/// Soil as a Hooke elastic solid (Section 2.2.3 and 3.3, Eq. 24-26, 35-42): the stress rate of
/// Hooke's law with the Jaumann rotation terms, Monaghan's artificial viscosity and Gray and
/// Monaghan's artificial stress against the tensile instability, integrated explicitly.
#include "isph/sph.hpp"

namespace isph {

struct ElasticMaterial {
  double density = 1540.0;        ///< rest density [kg/m^3]
  double youngs_modulus = 1.0e6;  ///< E [Pa]
  double poisson_ratio = 0.3;     ///< nu (the paper writes lambda)
  double alpha = 0.1;             ///< artificial viscosity, linear (Eq. 39-40)
  double beta = 0.0;              ///< artificial viscosity, quadratic
  double artificial_stress = 0.3; ///< epsilon of Eq. 41-42 (acts in tension only)
  double exponent = 4.0;          ///< n of f_ij = (W_ij / W(dx))^n

  double bulk_modulus() const { return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)); }
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  /// c0 = sqrt(K / rho0), the sound speed of the artificial viscosity and of the time step.
  double sound_speed() const { return std::sqrt(bulk_modulus() / density); }
};

/// Eq. 35/38-42 at every elastic particle (phase Soil): dv/dt = sum_j m_j (sigma_i / rho_i^2 +
/// sigma_j / rho_j^2 - Pi_ij I + f_ij^n (R_i + R_j)) . grad_i W_ij + g, with Pi_ij Monaghan's
/// viscosity (c0, h) and R the artificial stress. Walls are the clamp: they take part in the sums
/// like solid particles (Gray et al. 2001) but are not accelerated (zero in `acc`).
template <int D>
void elastic_acceleration(const SphContext<D>& c, const ElasticMaterial& mat, double dx,
                          const Vec<D>& gravity, std::vector<Vec<D>>& acc);

/// Eq. 36-37 with the Jaumann rate, at elastic particles and walls (whose stress evolves with the
/// velocity gradient they see): d sigma/dt = 2G (eps_dot - tr(eps_dot)/3 I) + K tr(eps_dot) I
/// + sigma Omega^T + Omega sigma, eps_dot and Omega the symmetric and antisymmetric parts of
/// grad v = sum_j (m_j / rho_j) (v_j - v_i) (x) grad_i W_ij; and d rho / dt = -rho tr(eps_dot).
/// In 2D this is plane strain.
template <int D>
void elastic_stress_rate(const SphContext<D>& c, const ElasticMaterial& mat,
                         std::vector<Mat<D>>& stress_rate, std::vector<double>& density_rate);

/// One leapfrog step of the solid (kick, then stress, density and drift from the new velocity):
/// v += dt a(x, sigma); sigma += dt sigma_dot(v); rho += dt rho_dot(v); x += dt v. Symplectic for
/// the linear elastic oscillator, so an undamped plate keeps its amplitude.
template <int D>
void elastic_substep(const SphContext<D>& c, const ElasticMaterial& mat, double dx,
                     const Vec<D>& gravity, double dt);

/// The artificial stress R_i of Eq. 41-42 from the stress and density of one particle.
template <int D>
Mat<D> artificial_stress(const Mat<D>& sigma, double rho, double epsilon);

/// Stable explicit step of the solid: 0.2 h / (c0 + max |v|) (Eq. 35's sub-step, method.md).
inline double elastic_time_step(const ElasticMaterial& mat, double h, double max_speed) {
  return 0.2 * h / (mat.sound_speed() + max_speed);
}

} // namespace isph
