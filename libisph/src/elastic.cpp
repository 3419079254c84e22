#include "isph/elastic.hpp"
#include <Eigen/Eigenvalues>

namespace isph {

template <int D>
Mat<D> artificial_stress(const Mat<D>& sigma, double rho, double epsilon) {
  const Eigen::SelfAdjointEigenSolver<Mat<D>> eig(sigma);
  Vec<D> r = Vec<D>::Zero();
  for (int a = 0; a < D; ++a)
    if (eig.eigenvalues()[a] > 0.0) r[a] = -epsilon * eig.eigenvalues()[a] / (rho * rho);
  return eig.eigenvectors() * r.asDiagonal() * eig.eigenvectors().transpose();
}

namespace {
template <int D>
bool is_solid(const Particles<D>& P, std::size_t j) {
  return P.phase[j] == Phase::Soil || P.phase[j] == Phase::Wall;
}
} // namespace

template <int D>
void elastic_acceleration(const SphContext<D>& c, const ElasticMaterial& mat, double dx,
                          const Vec<D>& gravity, std::vector<Vec<D>>& acc) {
  const auto& P = c.particles;
  const std::size_t n = P.size();
  acc.assign(n, Vec<D>::Zero());
  std::vector<Mat<D>> R(n, Mat<D>::Zero());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (is_solid(P, i)) R[i] = artificial_stress<D>(P.stress[i], P.rho[i], mat.artificial_stress);
  const double c0 = mat.sound_speed(), h = c.kernel.h(), w_dx = c.kernel.W(dx);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (P.phase[i] != Phase::Soil) continue;
    const Mat<D> si = P.stress[i] / (P.rho[i] * P.rho[i]);
    Vec<D> a = Vec<D>::Zero();
    c.for_each_pair(i, [&](const Pair<D>& q) {
      const std::size_t j = q.j;
      if (!is_solid(P, j)) return;
      // Monaghan's viscosity, only between approaching particles.
      const double vr = (P.v[i] - P.v[j]).dot(q.rij);
      double pi_ij = 0.0;
      if (vr < 0.0) {
        const double mu = h * vr / (q.r * q.r + 0.01 * h * h);
        pi_ij = (-mat.alpha * c0 * mu + mat.beta * mu * mu) / (0.5 * (P.rho[i] + P.rho[j]));
      }
      const double f = std::pow(q.W / w_dx, mat.exponent);
      const Mat<D> t =
          si + P.stress[j] / (P.rho[j] * P.rho[j]) + f * (R[i] + R[j]) - pi_ij * Mat<D>::Identity();
      a.noalias() += P.m[j] * t * q.gradW();
    });
    acc[i] = a + gravity;
  }
}

template <int D>
void elastic_stress_rate(const SphContext<D>& c, const ElasticMaterial& mat,
                         std::vector<Mat<D>>& stress_rate, std::vector<double>& density_rate) {
  const auto& P = c.particles;
  const std::size_t n = P.size();
  stress_rate.assign(n, Mat<D>::Zero());
  density_rate.assign(n, 0.0);
  const double K = mat.bulk_modulus(), G = mat.shear_modulus();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_solid(P, i)) continue;
    Mat<D> grad_v = Mat<D>::Zero();
    c.for_each_pair(i, [&](const Pair<D>& q) {
      if (!is_solid(P, q.j)) return;
      grad_v.noalias() += (P.m[q.j] / P.rho[q.j]) * (P.v[q.j] - P.v[i]) * q.gradW().transpose();
    });
    const Mat<D> eps = 0.5 * (grad_v + grad_v.transpose());
    const Mat<D> omega = 0.5 * (grad_v - grad_v.transpose());
    const double tr = eps.trace();
    const Mat<D> dev = eps - (tr / 3.0) * Mat<D>::Identity();
    stress_rate[i] = 2.0 * G * dev + K * tr * Mat<D>::Identity() + P.stress[i] * omega.transpose() +
                     omega * P.stress[i];
    density_rate[i] = -P.rho[i] * tr;
  }
}

template <int D>
void elastic_substep(const SphContext<D>& c, const ElasticMaterial& mat, double dx,
                     const Vec<D>& gravity, double dt) {
  auto& P = c.particles;
  const std::size_t n = P.size();
  std::vector<Vec<D>> acc;
  elastic_acceleration(c, mat, dx, gravity, acc);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (P.phase[i] == Phase::Soil) P.v[i] += dt * acc[i];
  std::vector<Mat<D>> ds;
  std::vector<double> dr;
  elastic_stress_rate(c, mat, ds, dr);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_solid(P, i)) continue;
    P.stress[i] += dt * ds[i];
    P.rho[i] += dt * dr[i];
    if (P.phase[i] == Phase::Soil) P.x[i] += dt * P.v[i];
  }
}

template Mat<2> artificial_stress<2>(const Mat<2>&, double, double);
template Mat<3> artificial_stress<3>(const Mat<3>&, double, double);
#define ISPH_INSTANTIATE(D)                                                                        \
  template void elastic_acceleration<D>(const SphContext<D>&, const ElasticMaterial&, double,      \
                                        const Vec<D>&, std::vector<Vec<D>>&);                      \
  template void elastic_stress_rate<D>(const SphContext<D>&, const ElasticMaterial&,               \
                                       std::vector<Mat<D>>&, std::vector<double>&);                \
  template void elastic_substep<D>(const SphContext<D>&, const ElasticMaterial&, double,           \
                                   const Vec<D>&, double);
ISPH_INSTANTIATE(2)
ISPH_INSTANTIATE(3)

} // namespace isph
