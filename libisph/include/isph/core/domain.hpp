#pragma once
/// \file domain.hpp
/// The computational box: its bounds, which axes are periodic, and the minimum-image distance.
#include "isph/core/types.hpp"
#include <array>
#include <cmath>

namespace isph {

/// An axis-aligned box [lo, hi]. Along a periodic axis a particle leaving at hi re-enters at lo and
/// pair distances use the minimum image; along the others a particle outside the box has escaped.
template <int D>
struct Domain {
  Vec<D> lo = Vec<D>::Zero();
  Vec<D> hi = Vec<D>::Ones();
  std::array<bool, D> periodic{};

  Vec<D> length() const { return hi - lo; }

  /// r_i - r_j, folded to the nearest periodic image.
  Vec<D> separation(const Vec<D>& xi, const Vec<D>& xj) const {
    Vec<D> d = xi - xj;
    for (int a = 0; a < D; ++a)
      if (periodic[a]) {
        const double L = hi[a] - lo[a];
        d[a] -= L * std::round(d[a] / L);
      }
    return d;
  }

  /// Brings a position back into [lo, hi) along the periodic axes.
  void wrap(Vec<D>& x) const {
    for (int a = 0; a < D; ++a)
      if (periodic[a]) {
        const double L = hi[a] - lo[a];
        x[a] -= L * std::floor((x[a] - lo[a]) / L);
      }
  }

  /// True when x lies inside the box along every non-periodic axis.
  bool contains(const Vec<D>& x) const {
    for (int a = 0; a < D; ++a)
      if (!periodic[a] && (x[a] < lo[a] || x[a] > hi[a])) return false;
    return true;
  }
};

} // namespace isph
