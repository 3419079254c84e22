#pragma once
/// \file particles.hpp
/// The particle store: one array per field (structure of arrays), shared by every physics model.
#include "isph/core/types.hpp"
#include <algorithm>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

namespace isph {

/// Structure-of-arrays particle storage. Every per-particle field is a separate contiguous
/// array indexed by the particle's current slot; `id` is the particle's permanent number, kept
/// through the space-filling-curve reordering so that output can be matched across frames.
template <int D>
struct Particles {
  std::vector<Vec<D>> x;    ///< position [m]
  std::vector<Vec<D>> v;    ///< velocity [m/s]
  std::vector<double> p;    ///< pressure [Pa]
  std::vector<double> rho;  ///< SPH density sum_j m_j W_ij [kg/m^3]
  std::vector<double> rho0; ///< rest density of the particle's material [kg/m^3]
  std::vector<double> m;    ///< mass [kg]
  std::vector<double> mu;   ///< constitutive dynamic viscosity this step [Pa s]
  std::vector<double> mu_t; ///< eddy (Smagorinsky) viscosity this step [Pa s]
  std::vector<Phase> phase; ///< what the particle is
  std::vector<PressureCondition> pressure_condition; ///< solved for, or why held at p = 0
  std::vector<std::uint32_t> id;                     ///< permanent particle number
  std::vector<std::uint16_t> body; ///< the scene body (region) the particle was seeded from
  std::vector<Mat<D>> stress;      ///< Cauchy stress of elastic solids [Pa] (zero elsewhere)

  std::size_t size() const { return x.size(); }

  /// Appends one particle; derived fields (rho, p, mu, pressure_condition) start at rest values.
  void add(const Vec<D>& pos, const Vec<D>& vel, double mass, double rest_density, Phase ph,
           std::uint16_t from_body = 0) {
    x.push_back(pos);
    v.push_back(vel);
    p.push_back(0.0);
    rho.push_back(rest_density);
    rho0.push_back(rest_density);
    m.push_back(mass);
    mu.push_back(0.0);
    mu_t.push_back(0.0);
    phase.push_back(ph);
    pressure_condition.push_back(PressureCondition::Solved);
    id.push_back(static_cast<std::uint32_t>(id.size()));
    body.push_back(from_body);
    stress.push_back(Mat<D>::Zero());
  }

  /// Reorders every field so that new slot k holds old slot order[k].
  void permute(const std::vector<std::uint32_t>& order);

  /// A store of copies of the given slots, slot k a copy of slots[k] (slots may repeat or be
  /// left out).
  Particles gather(const std::vector<std::uint32_t>& slots) const;

  /// Appends copies of every particle of `other`, in its order (a rank's ghosts after its own).
  void append(const Particles& other);

  /// Calls f on every per-particle array, in one fixed order (the one list of the fields, for
  /// permute() and checkpoints).
  template <class F>
  void for_each_field(F&& f) {
    f(x), f(v), f(p), f(rho), f(rho0), f(m), f(mu), f(mu_t), f(phase), f(pressure_condition), f(id),
        f(body), f(stress);
  }
  template <class F>
  void for_each_field(F&& f) const {
    const_cast<Particles*>(this)->for_each_field([&](const auto& field) { f(field); });
  }
};

/// Calls f(to_field, from_field) on each pair of same fields of two stores, in for_each_field's
/// order.
template <int D, class F>
void for_each_field_pair(Particles<D>& to, const Particles<D>& from, F&& f) {
  int k = 0;
  to.for_each_field([&](auto& t) {
    int j = 0;
    from.for_each_field([&](const auto& s) {
      if constexpr (std::is_same_v<std::decay_t<decltype(s)>, std::decay_t<decltype(t)>>)
        if (j == k) f(t, s);
      ++j;
    });
    ++k;
  });
}

/// The slot of an id the store holds no copy of (over several ranks: another rank's particle).
inline constexpr std::uint32_t kAbsentSlot = 0xffffffffu;

/// The store's slot of every permanent id (indexed by id, at least up to `top`; kAbsentSlot where
/// the store does not hold it), for the models that address particles by id across the store's
/// reordering and over ranks.
template <int D>
std::vector<std::uint32_t> slots_by_id(const Particles<D>& P, std::uint32_t top = 0) {
  for (const auto id : P.id)
    top = std::max(top, id);
  std::vector<std::uint32_t> slot(top + 1, kAbsentSlot);
  for (std::size_t i = 0; i < P.size(); ++i)
    slot[P.id[i]] = static_cast<std::uint32_t>(i);
  return slot;
}

/// The mean position of the particles of scene body `body` (a paddle's, a structure's); NaN in
/// every coordinate when the store holds none.
template <int D>
Vec<D> body_centre(const Particles<D>& P, int body) {
  Vec<D> sum = Vec<D>::Zero();
  double n = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.body[i] == body) sum += P.x[i], n += 1.0;
  return n > 0 ? Vec<D>(sum / n) : Vec<D>::Constant(std::numeric_limits<double>::quiet_NaN());
}

} // namespace isph
