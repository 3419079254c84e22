#pragma once
/// \file operators.hpp
/// The SPH operators of Eqs. 27-34, each evaluated at one particle i.
#include "isph/core/material_interface.hpp"

namespace isph {

/// sum_k dx^D W(|k| dx) over the nodes k of an infinite regular lattice (see
/// SphContext::full_support_sum).
inline double lattice_kernel_sum(const Kernel& k, double dx) {
  const int n = static_cast<int>(std::ceil(k.support() / dx)) + 1;
  const int nz = k.dim() == 3 ? n : 0;
  double s = 0.0;
  for (int a = -n; a <= n; ++a)
    for (int b = -n; b <= n; ++b)
      for (int c = -nz; c <= nz; ++c)
        s += k.W(dx * std::sqrt(double(a * a + b * b + c * c)));
  return s * std::pow(dx, k.dim());
}

/// Eq. 27 in its multi-material form: rho_i = rho0_i sum_j V_j W_ij (all phases, self included),
/// divided by the lattice sum. For one material it is sum_j m_j W_ij; with several, a water
/// particle next to soil must not count the soil's heavier masses as its own density.
template <int D>
double density(const SphContext<D>& c, std::size_t i) {
  double n = c.volume(i) * c.kernel.W(0.0);
  c.for_each_pair(i, [&](const Pair<D>& q) { n += c.volume(q.j) * q.W; });
  return c.particles.rho0[i] * n / c.full_support_sum;
}

/// Number density sum_j V_j W_ij divided by the lattice sum: 1 inside a full support of the initial
/// lattice, less at a free surface. Dry walls count: they are solid, only their pressure is absent,
/// and leaving them out would flag (and depressurise) the fluid along them.
template <int D>
double kernel_sum(const SphContext<D>& c, std::size_t i) {
  double s = c.volume(i) * c.kernel.W(0.0);
  c.for_each_pair(i, [&](const Pair<D>& q) { s += c.volume(q.j) * q.W; });
  return s / c.full_support_sum;
}

/// Eq. 28/32: div f_i = sum_j V_j (f_j - f_i) . grad_i W_ij.
template <int D>
double divergence(const SphContext<D>& c, const std::vector<Vec<D>>& f, std::size_t i) {
  double d = 0.0;
  c.for_each_pair(i,
                  [&](const Pair<D>& q) { d += c.volume(q.j) * (f[q.j] - f[i]).dot(q.gradW()); });
  return d;
}

/// grad f_i = sum_j V_j (f_j - f_i) grad_i W_ij (exact for a linear field in a full support).
template <int D>
Vec<D> gradient(const SphContext<D>& c, const std::vector<double>& f, std::size_t i) {
  Vec<D> g = Vec<D>::Zero();
  c.for_each_pair(i, [&](const Pair<D>& q) { g += c.volume(q.j) * (f[q.j] - f[i]) * q.gradW(); });
  return g;
}

/// Velocity gradient (grad v)_ab = d v_a / d x_b = sum_j V_j (v_j - v_i)_a (grad_i W_ij)_b.
template <int D>
Mat<D> velocity_gradient(const SphContext<D>& c, const std::vector<Vec<D>>& v, std::size_t i) {
  Mat<D> g = Mat<D>::Zero();
  c.for_each_pair(i, [&](const Pair<D>& q) {
    g.noalias() += c.volume(q.j) * (v[q.j] - v[i]) * q.gradW().transpose();
  });
  return g;
}

/// Eq. 29/31, symmetric (momentum-conserving) pressure gradient divided by density:
/// (grad p / rho)_i = sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad_i W_ij, with rest densities.
template <int D>
Vec<D> pressure_acceleration(const SphContext<D>& c, const std::vector<double>& p, std::size_t i) {
  const auto& P = c.particles;
  const double pi = p[i] / (P.rho0[i] * P.rho0[i]);
  Vec<D> g = Vec<D>::Zero();
  c.for_each_wet_pair(i, [&](const Pair<D>& q) {
    g += P.m[q.j] * (pi + p[q.j] / (P.rho0[q.j] * P.rho0[q.j])) * q.gradW();
  });
  return g;
}

/// The density by which pair (i, j) divides its pressure difference: the mean density along the
/// segment from i to j. Only then is hydrostatic pressure an equilibrium across a density jump:
/// along a straight segment p_j - p_i = g . (x_j - x_i) times that mean, for any interface shape,
/// so the corrector sees a linear field and the Laplacian the single-density one. The arithmetic
/// mean (rho_i + rho_j) / 2 is that only when the interface halves the segment; otherwise it leaves
/// g (rho_s - rho_w) (b - a) / (2 rho_pair) per pair (a, b the two materials' shares), a forcing
/// the projection cannot remove (it set a two-layer column sloshing). The crossing is read off the
/// interface plane seen by whichever of i, j lies nearer to it (material_interface.hpp). A wall or
/// structure particle stands for the fluid continued into it: it takes the density of the material
/// on its side of its fluid partner's interface plane (its partner's where the partner sees no
/// interface); its own water density would push soil off the walls by the density ratio.
template <int D>
double pair_density(const SphContext<D>& c, std::size_t i, const Pair<D>& q) {
  const auto& P = c.particles;
  const std::size_t j = q.j;
  const bool fi = is_fluid(P.phase[i]), fj = is_fluid(P.phase[j]);
  if (fi && fj && P.rho0[i] == P.rho0[j]) return P.rho0[i];
  if (!c.interface) return fi ? P.rho0[i] : P.rho0[j];
  const auto& I = *c.interface;
  bool from_i = fi; // whose view of the interface plane: the fluid one's, or the nearer fluid one
  if (fi && fj) {
    const double di = std::abs(I.distance[i]), dj = std::abs(I.distance[j]);
    from_i = di < dj || (di == dj && i < j); // the same choice for (i, j) and (j, i)
  }
  const Vec<D>& n = I.normal[from_i ? i : j];
  if (n.isZero()) return fi && fj ? 0.5 * (P.rho0[i] + P.rho0[j]) : P.rho0[from_i ? i : j];
  // Signed distances (> 0 in the soil) of both ends from that plane; a wall end takes the
  // material on its side of it.
  const double phi_i = from_i ? I.distance[i] : I.distance[j] + n.dot(q.rij);
  const double phi_j = phi_i - n.dot(q.rij);
  const double rho_i = fi ? P.rho0[i] : I.density_at(phi_i);
  const double rho_j = fj ? P.rho0[j] : I.density_at(phi_j);
  if (rho_i == rho_j) return rho_i;
  const double share_i = phi_i * phi_j < 0.0 ? phi_i / (phi_i - phi_j) : 0.5;
  return share_i * rho_i + (1.0 - share_i) * rho_j;
}

/// First-order-consistent pressure gradient divided by density (kernel-gradient correction,
/// Bonet & Lok 1999): M_i^{-1} sum_j V_j (p_j - p_i) grad_i W_ij 2 / (rho_i + rho_j) with
/// M_i = -sum_j V_j grad_i W_ij (x) r_ij (the identity in a full support). Exact for a linear
/// pressure also where the support is cut by the free surface or a wall, so still water stays
/// still; where M_i is near-singular (a particle with few neighbours) the uncorrected difference is
/// used. Not momentum-conserving pairwise, unlike pressure_acceleration().
template <int D>
Vec<D> corrected_pressure_acceleration(const SphContext<D>& c, const std::vector<double>& p,
                                       std::size_t i) {
  Vec<D> g = Vec<D>::Zero();
  Mat<D> M = Mat<D>::Zero();
  c.for_each_wet_pair(i, [&](const Pair<D>& q) {
    const double V = c.volume(q.j);
    const Vec<D> gw = q.gradW();
    // 1/rho of the pair as in the PPE's coefficients: across a density jump the corrector then
    // removes the divergence the PPE solved for.
    g += V * (p[q.j] - p[i]) / pair_density(c, i, q) * gw;
    M.noalias() -= V * gw * q.rij.transpose();
  });
  // M is near the identity in a full support; |det M| well below it means too few neighbours.
  if (std::abs(M.determinant()) > 0.1) g = M.inverse() * g;
  return g;
}

/// First-order reconstruction of the field f at fluid particle i from its fluid neighbours:
/// Shepard's average sum_j W_ij f_j / sum_j W_ij (i included) is a linear field's value at the
/// neighbours' centroid x_bar; the corrected gradient times (x_i - x_bar) takes it to x_i, so that
/// the reconstruction is exact for a linear field also where the support is cut by a free surface
/// or a wall. Where the fluid neighbours' M is near-singular, Shepard's average alone.
template <int D>
Vec<D> linear_reconstruction(const SphContext<D>& c, const std::vector<Vec<D>>& f, std::size_t i) {
  const auto& P = c.particles;
  const double w0 = c.kernel.W(0.0);
  Vec<D> sum = w0 * f[i], to_centroid = Vec<D>::Zero();
  Mat<D> M = Mat<D>::Zero(), grad = Mat<D>::Zero();
  double weight = w0;
  c.for_each_pair(i, [&](const Pair<D>& q) {
    if (!is_fluid(P.phase[q.j])) return;
    const double V = c.volume(q.j);
    sum += q.W * f[q.j];
    weight += q.W;
    to_centroid -= q.W * q.rij; // rij = x_i - x_j
    M.noalias() -= V * q.gradW() * q.rij.transpose();
    grad.noalias() += V * (f[q.j] - f[i]) * q.gradW().transpose();
  });
  const Vec<D> shepard = sum / weight;
  if (std::abs(M.determinant()) <= 0.1) return shepard;
  // grad = (grad f) M for a linear f (M is symmetric), to_centroid / weight = x_bar - x_i.
  return shepard - grad * M.inverse() * to_centroid / weight;
}

/// eta^2 = 1e-4 h^2 keeps the Morris-type Laplacians finite as r -> 0 (Eq. 33-34).
inline double laplacian_eta2(const Kernel& k) {
  return 1e-4 * k.h() * k.h();
}

/// Coupling c_ij >= 0 of the Laplacian div((1/rho) grad f)_i = -sum_j c_ij (f_i - f_j)
/// (Eq. 34 with the denominator r^2 + eta^2, the paper's r + eta^2 being a misprint). The density
/// enters as (V_i + V_j) / rho_ij with rest volumes and the segment density of pair_density():
/// Cummins and Rudman's 8 m / (rho_i + rho_j)^2 where the interface halves the pair, symmetric
/// (c_ij = c_ji) always, and equal to the corrector's 1 / rho_ij, so that the Laplacian stays the
/// divergence of the gradient the corrector applies.
template <int D>
double laplacian_coefficient(const SphContext<D>& c, std::size_t i, const Pair<D>& q) {
  return -(c.volume(i) + c.volume(q.j)) / pair_density(c, i, q) * q.r * q.r * q.F /
         (q.r * q.r + laplacian_eta2(c.kernel));
}

/// div((1/rho) grad f)_i (Eq. 34); times rho0 it is the Laplacian of f for a single density.
template <int D>
double laplacian(const SphContext<D>& c, const std::vector<double>& f, std::size_t i) {
  double l = 0.0;
  c.for_each_pair(i,
                  [&](const Pair<D>& q) { l -= laplacian_coefficient(c, i, q) * (f[i] - f[q.j]); });
  return l;
}

} // namespace isph
