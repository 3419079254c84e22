#pragma once
/// \file pressure_poisson.hpp
/// Assembly and solution of the pressure Poisson equation (Eq. 18) with its wall condition.
#include "isph/config.hpp"
#include "isph/sph.hpp"
#include <Eigen/SparseCore>
#include <memory>

namespace isph {

struct PressureStats {
  int unknowns = 0;
  int iterations = 0;
  double residual = 0.0;        ///< relative residual |b - A p| / |b|
  double assemble_seconds = 0.0;
  double solve_seconds = 0.0;
};

/// Solves, at the predicted positions x*,
///   div((1/rho) grad p)_i = div(v*)_i / dt + gamma (rho0 - rho*_i) / (rho0 dt^2)   (Eq. 18)
/// for every fluid particle not on the free surface (free-surface particles: p = 0, Dirichlet).
/// Wall particles are unknowns too; their row is the projection's Neumann condition: the pressure
/// gradient must bring the predicted velocity back to the wall's, grad p / rho = (v*_f - v_w) / dt,
/// written as a pressure extrapolation from the fluid (the form of Adami et al. 2012; at rest
/// v* = g dt and it is their hydrostatic p_w = p_f + rho g . (x_w - x_f)):
///   sum_f c_wf (p_w - p_f) = sum_f c_wf rho0_f (v*_f - v_w) . (x_w - x_f) / dt,
/// weighted by the same coefficients c_ij as the fluid rows, which makes the whole matrix
/// symmetric positive definite: CG and CHOLMOD apply. Pressures of particles outside the system
/// are set to 0. The previous pressure is the initial guess of the iterative solvers.
template <int D>
class PressurePoisson {
public:
  explicit PressurePoisson(const PressureSettings& s);
  ~PressurePoisson();

  PressureStats solve(const SphContext<D>& c, const std::vector<Vec<D>>& v_star, double dt);

private:
  struct Impl;
  PressureSettings settings_;
  std::unique_ptr<Impl> impl_;
};

} // namespace isph
