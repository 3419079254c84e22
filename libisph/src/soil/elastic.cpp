#include "isph/soil/elastic.hpp"
#include "isph/core/ranks.hpp"
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

namespace isph {

template <int D>
Mat<D> hooke_pk2(const ElasticMaterial& mat, const Mat<D>& F) {
  const Mat<D> E = 0.5 * (F.transpose() * F - Mat<D>::Identity());
  const double G = mat.shear_modulus(), lambda = mat.bulk_modulus() - 2.0 * G / 3.0;
  return lambda * E.trace() * Mat<D>::Identity() + 2.0 * G * E;
}

namespace {

/// The slots below `owned` of the solid's particles, then of the walls within `support` of one of
/// the solid's particles (the clamp), each in store order.
template <int D>
std::vector<std::size_t> solid_then_clamp(const Particles<D>& P, std::size_t owned,
                                          const Domain<D>& domain, double support) {
  const std::size_t n = P.size();
  std::vector<std::size_t> slots;
  NeighbourList<D> all;
  all.build(P.x, domain, support);
  std::vector<char> clamp(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (P.phase[i] != Phase::ElasticSoil) continue;
    if (i < owned) slots.push_back(i);
    for (auto it = all.begin(i); it != all.end(i); ++it)
      if (P.phase[*it] == Phase::Wall) clamp[*it] = 1;
  }
  for (std::size_t i = 0; i < owned; ++i)
    if (clamp[i]) slots.push_back(i);
  return slots;
}

} // namespace

template <int D>
Particles<D> ElasticSolid<D>::members(const Particles<D>& P, std::size_t owned,
                                      const Domain<D>& domain, double support) {
  const std::vector<std::size_t> slots = solid_then_clamp(P, owned, domain, support);
  return P.gather(std::vector<std::uint32_t>(slots.begin(), slots.end()));
}

template <int D>
ElasticSolid<D>::ElasticSolid(const Particles<D>& P, const Kernel& kernel, const Domain<D>& domain,
                              const ElasticMaterial& mat)
    : mat_(mat), kernel_(kernel), domain_(domain) {
  const double support = kernel.support();
  const std::vector<std::size_t> slots = solid_then_clamp(P, P.size(), domain, support);
  solid_count_ = static_cast<std::size_t>(std::count_if(
      slots.begin(), slots.end(), [&](std::size_t i) { return P.phase[i] == Phase::ElasticSoil; }));
  if (solid_count_ == 0) return;
  const std::size_t m = slots.size();
  ids_.resize(m);
  x_.resize(m);
  v_.assign(m, Vec<D>::Zero());
  V0_.resize(m);
  for (std::size_t k = 0; k < m; ++k) {
    ids_[k] = P.id[slots[k]];
    x_[k] = P.x[slots[k]];
    v_[k] = k < solid_count_ ? P.v[slots[k]] : Vec<D>::Zero();
    V0_[k] = P.m[slots[k]] / P.rho0[slots[k]];
  }
  // Reference neighbours, kernel gradients and the correction B_k = (sum_j V0_j (x_j - x_k) (x)
  // grad W_kj)^-1, which makes F exact for any linear deformation, also at free surfaces.
  NeighbourList<D> ref;
  ref.build(x_, domain, support);
  offset_.assign(m + 1, 0);
  B_.assign(m, Mat<D>::Identity());
  S0_.assign(m, Mat<D>::Zero());
  for (std::size_t k = 0; k < m; ++k) {
    Mat<D> M = Mat<D>::Zero();
    for (auto it = ref.begin(k); it != ref.end(k); ++it) {
      const Vec<D> rkj = domain.separation(x_[k], x_[*it]);
      const double r = rkj.norm();
      if (r >= support) continue;
      const Vec<D> g = rkj * kernel.dW_over_r(r);
      nbr_.push_back(*it);
      grad0_.push_back(g);
      M.noalias() -= V0_[*it] * rkj * g.transpose();
    }
    offset_[k + 1] = nbr_.size();
    // A particle with too few neighbours for a gradient keeps the plain SPH sum.
    if (std::abs(M.determinant()) > 1e-3) B_[k] = M.inverse();
  }
}

template <int D>
Mat<D> ElasticSolid<D>::deformation_gradient(std::size_t k) const {
  Mat<D> A = Mat<D>::Zero();
  for (std::size_t e = offset_[k]; e < offset_[k + 1]; ++e)
    A.noalias() += V0_[nbr_[e]] * domain_.separation(x_[nbr_[e]], x_[k]) * grad0_[e].transpose();
  return A * B_[k];
}

template <int D>
void ElasticSolid<D>::acceleration(const Vec<D>& gravity, std::vector<Vec<D>>& acc) const {
  const std::size_t m = ids_.size();
  // P_k B_k per particle (first Piola-Kirchhoff stress P = F S, S with the initial stress S0,
  // times the correction).
  std::vector<Mat<D>> PB(m);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < m; ++k) {
    const Mat<D> F = deformation_gradient(k);
    PB[k] = F * (hooke_pk2<D>(mat_, F) + S0_[k]) * B_[k];
  }
  const double rho0 = mat_.density, c0 = mat_.sound_speed(), h = kernel_.h();
  acc.assign(solid_count_, Vec<D>::Zero());
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < solid_count_; ++k) {
    // rho0 dv/dt = div_0 P: the force -dPi/dx_k of the stored energy Pi = sum V0 psi(F), so
    // momentum and (up to the viscosity) energy are conserved pair by pair.
    Vec<D> f = Vec<D>::Zero();
    for (std::size_t e = offset_[k]; e < offset_[k + 1]; ++e) {
      const std::uint32_t j = nbr_[e];
      f.noalias() += V0_[j] * (PB[k] + PB[j]) * grad0_[e];
      // Monaghan's viscosity (Eq. 39-40) between approaching pairs, in the current configuration.
      const Vec<D> rkj = domain_.separation(x_[k], x_[j]);
      const double vr = (v_[k] - v_[j]).dot(rkj);
      if (vr >= 0.0) continue;
      const double r2 = rkj.squaredNorm();
      const double mu = h * vr / (r2 + 0.01 * h * h);
      const double pi = (-mat_.law.artificial_viscosity * c0 * mu +
                         mat_.law.artificial_viscosity_quadratic * mu * mu) /
                        rho0;
      f.noalias() -= V0_[j] * rho0 * pi * rkj * kernel_.dW_over_r(std::sqrt(r2));
    }
    acc[k] = f / rho0 + gravity;
  }
}

template <int D>
void ElasticSolid<D>::prestress_geostatic(const Particles<D>& P, const Vec<D>& gravity, double dx,
                                          const std::vector<Vec<D>>& load) {
  const double g = gravity.norm();
  if (empty() || g == 0.0) return;
  const Vec<D> down = gravity / g;
  // Columns along gravity: the lattice cell of the position projected on the plane normal to it.
  const auto column = [&](const Vec<D>& x) {
    const Vec<D> lateral = x - x.dot(down) * down;
    std::array<long, D> key{};
    for (int a = 0; a < D; ++a)
      key[a] = static_cast<long>(std::floor(lateral[a] / dx));
    return key;
  };
  struct Item {
    double depth;     ///< position along gravity
    double weight;    ///< per unit lateral area [Pa]
    std::size_t slot; ///< compact slot
  };
  std::map<std::array<long, D>, std::vector<Item>> columns;
  const double area = std::pow(dx, D - 1);
  gather(P);
  load_.assign(solid_count_, Vec<D>::Zero());
  if (!load.empty()) set_load(P, [&](std::size_t i) { return load[i]; });
  // What loads the soil: its weight and `load`; the clamping walls carry on the soil's stress as
  // if they were soil, so that the stress does not jump to zero at them (the jump would push the
  // bottom rows off the floor).
  for (std::size_t k = 0; k < ids_.size(); ++k) {
    const double m = mat_.density * V0_[k];
    double w = m * g;
    if (k < solid_count_) w += m * load_[k].dot(down);
    columns[column(x_[k])].push_back({x_[k].dot(down), w / area, k});
  }
  const double K0 = mat_.law.poisson_ratio / (1.0 - mat_.law.poisson_ratio);
  const Mat<D> vertical = down * down.transpose();
  const Mat<D> lateral = Mat<D>::Identity() - vertical;
  for (auto& [key, items] : columns) {
    std::sort(items.begin(), items.end(),
              [](const Item& a, const Item& b) { return a.depth < b.depth; });
    double above = 0.0;
    for (const auto& it : items) {
      const double sigma_v = -(above + 0.5 * it.weight);
      S0_[it.slot] = sigma_v * (vertical + K0 * lateral);
      above += it.weight;
    }
  }
}

template <int D>
double ElasticSolid<D>::time_step() const {
  double vmax = 0.0;
  for (std::size_t k = 0; k < solid_count_; ++k)
    vmax = std::max(vmax, v_[k].norm());
  return 0.2 * kernel_.h() / (mat_.wave_speed() + vmax);
}

template <int D>
std::size_t ElasticSolid<D>::owned(const Particles<D>& P) const {
  return ranks_ ? ranks_->owned() : P.size();
}

template <int D>
void ElasticSolid<D>::gather(const Particles<D>& P) {
  slot_of_id_ = slots_by_id(P, *std::max_element(ids_.begin(), ids_.end()));
  for (std::size_t k = 0; k < solid_count_; ++k) {
    const std::uint32_t i = slot_of_id_[ids_[k]];
    if (i == kAbsentSlot) continue; // another rank's, the same in every rank's copy
    x_[k] = P.x[i];
    v_[k] = P.v[i];
  }
}

template <int D>
template <class F>
void ElasticSolid<D>::set_load(const Particles<D>& P, F&& load_at) {
  const std::size_t own = owned(P);
  std::vector<double> flat(ranks_ ? solid_count_ * D : 0, 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < solid_count_; ++k) {
    const std::uint32_t i = slot_of_id_[ids_[k]];
    if (i == kAbsentSlot || i >= own) continue;
    load_[k] = load_at(i);
    if (ranks_) Eigen::Map<Vec<D>>(flat.data() + k * D) = load_[k];
  }
  if (!ranks_) return;
  ranks_->sum_in_place(flat);
  for (std::size_t k = 0; k < solid_count_; ++k)
    load_[k] = Eigen::Map<const Vec<D>>(flat.data() + k * D);
}

template <int D>
void ElasticSolid<D>::scatter(Particles<D>& P) const {
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < ids_.size(); ++k) {
    const std::uint32_t i = slot_of_id_[ids_[k]];
    if (i == kAbsentSlot) continue;
    const Mat<D> F = deformation_gradient(k);
    const double J = F.determinant();
    P.stress[i] = F * (hooke_pk2<D>(mat_, F) + S0_[k]) * F.transpose() / J; // Cauchy stress
    if (k >= solid_count_) continue;
    Vec<D> x = x_[k];
    domain_.wrap(x);
    P.x[i] = x;
    P.v[i] = v_[k];
    P.rho[i] = P.rho0[i] / J;
  }
}

template <int D>
int ElasticSolid<D>::substeps(const Vec<D>& gravity, double dt, const std::vector<Vec<D>>& extra) {
  const int n = std::max(1, static_cast<int>(std::ceil(dt / time_step())));
  const double h = dt / n;
  std::vector<Vec<D>> acc;
  for (int s = 0; s < n; ++s) {
    acceleration(gravity, acc);
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < solid_count_; ++k) {
      v_[k] += h * (extra.empty() ? acc[k] : Vec<D>(acc[k] + extra[k]));
      x_[k] += h * v_[k];
    }
  }
  return n;
}

template <int D>
std::vector<std::size_t> ElasticSolid<D>::slots(const Particles<D>& P) const {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < owned(P); ++i)
    if (P.phase[i] == Phase::ElasticSoil) out.push_back(i);
  return out;
}

template <int D>
int ElasticSolid<D>::predict(const Particles<D>& P, const Vec<D>& gravity, double dt) {
  if (empty()) return 0;
  gather(P);
  x_start_.assign(x_.begin(), x_.begin() + solid_count_);
  v_start_.assign(v_.begin(), v_.begin() + solid_count_);
  return substeps(gravity, dt, load_);
}

template <int D>
void ElasticSolid<D>::velocity(std::vector<Vec<D>>& v) const {
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < solid_count_; ++k)
    if (const std::uint32_t i = slot_of_id_[ids_[k]]; i != kAbsentSlot) v[i] = v_[k];
}

template <int D>
int ElasticSolid<D>::respond(const Particles<D>& P, const Vec<D>& gravity,
                             const std::vector<Vec<D>>& force, double dt) {
  if (empty()) return 0;
  load_.resize(solid_count_); // initial_stress: none leaves it unset
  set_load(P, [&](std::size_t i) { return Vec<D>(force[i] / P.m[i]); });
  std::copy(x_start_.begin(), x_start_.end(), x_.begin()); // the clamp after them stays
  std::copy(v_start_.begin(), v_start_.end(), v_.begin());
  return substeps(gravity, dt, load_);
}

template <int D>
void ElasticSolid<D>::commit(Particles<D>& P) const {
  if (!empty()) scatter(P);
}

template <int D>
void ElasticSolid<D>::save(StateWriter& w) const {
  w.section("elastic solid");
  w.array(x_);
  w.array(v_);
  w.array(load_);
}

template <int D>
void ElasticSolid<D>::restore(StateReader& r) {
  r.expect("elastic solid");
  const std::size_t n = x_.size();
  r.array(x_, n, "the elastic soil's positions");
  r.array(v_, n, "the elastic soil's velocities");
  r.array(load_);
  if (!load_.empty() && load_.size() != solid_count_)
    throw StateError(r.fmt("the elastic soil's load does not fit the scene's soil"));
}

template <int D>
int ElasticSolid<D>::advance(Particles<D>& P, const Vec<D>& gravity, double dt) {
  if (empty()) return 0;
  gather(P);
  const int n = substeps(gravity, dt, {});
  scatter(P);
  return n;
}

#define ISPH_INSTANTIATE(D)                                                                        \
  template Mat<D> hooke_pk2<D>(const ElasticMaterial&, const Mat<D>&);                             \
  template class ElasticSolid<D>;
ISPH_INSTANTIATE(2)
ISPH_INSTANTIATE(3)

} // namespace isph
