#include "isph/core/material_interface.hpp"
#include "isph/core/ranks.hpp"
#include <algorithm>
#include <cmath>

namespace isph {

HalfSpaceFraction::HalfSpaceFraction(const Kernel& kernel, double dx) : dx_(dx) {
  // Row weights w_k = sum over the lattice nodes of row k (distance k dx from the particle along
  // the normal) of W; the particle at s = (m + 1/2) dx from the interface sees the rows k >= -m on
  // its own side.
  const int rows = static_cast<int>(std::ceil(kernel.support() / dx));
  const int across = kernel.dim() == 3 ? rows : 0;
  std::vector<double> w(2 * rows + 1, 0.0);
  for (int k = -rows; k <= rows; ++k)
    for (int a = -rows; a <= rows; ++a)
      for (int b = -across; b <= across; ++b)
        w[k + rows] += kernel.W(dx * std::sqrt(double(k * k + a * a + b * b)));
  double total = 0.0;
  for (double x : w)
    total += x;
  // fraction_[m] = H((m + 1/2) dx - rows dx), m = 0 .. 2 rows: the soil rows are k >= -(m - rows).
  fraction_.assign(2 * rows + 1, 0.0);
  for (int m = 0; m <= 2 * rows; ++m) {
    double in = 0.0;
    for (int k = rows - m; k <= rows; ++k)
      in += w[k + rows];
    fraction_[m] = in / total;
  }
  offset_ = rows - 0.5;
}

double HalfSpaceFraction::operator()(double s) const {
  const double u = std::clamp(s / dx_ + offset_, 0.0, double(fraction_.size() - 1));
  const int a = std::min(static_cast<int>(u), static_cast<int>(fraction_.size()) - 2);
  return fraction_[a] + (u - a) * (fraction_[a + 1] - fraction_[a]);
}

double HalfSpaceFraction::inverse(double c) const {
  if (c <= fraction_.front()) return -offset_ * dx_;
  if (c >= fraction_.back()) return (fraction_.size() - 1 - offset_) * dx_;
  const auto it = std::upper_bound(fraction_.begin(), fraction_.end(), c);
  const int a = static_cast<int>(it - fraction_.begin()) - 1;
  const double span = fraction_[a + 1] - fraction_[a];
  const double u = a + (span > 0.0 ? (c - fraction_[a]) / span : 0.0);
  return (u - offset_) * dx_;
}

template <int D>
void locate_interface(const SphContext<D>& c, const HalfSpaceFraction& H, MaterialInterface<D>& out,
                      const Ranks* ranks) {
  const auto& P = c.particles;
  const std::size_t n = P.size();
  out.soil_fraction.assign(n, 0.0);
  out.distance.assign(n, 0.0);
  out.normal.assign(n, Vec<D>::Zero());
  // The soil indicator: 1 for soil, 0 for water; a wall or structure particle next to fluid takes
  // the material of most of its fluid neighbours (by kernel weight), so that a support cut by a
  // wall sees the interface continued into it, as if mirrored (the fraction and the normal would
  // otherwise lean towards the wall, by 16 degrees next to it); -1 for solids away from fluid.
  std::vector<double> soil(n, -1.0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (is_fluid(P.phase[i])) {
      soil[i] = P.phase[i] == Phase::Soil ? 1.0 : 0.0;
      continue;
    }
    double all = 0.0, in_soil = 0.0;
    c.for_each_pair(i, [&](const Pair<D>& q) {
      if (!is_fluid(P.phase[q.j])) return;
      all += q.W;
      if (P.phase[q.j] == Phase::Soil) in_soil += q.W;
    });
    if (all > 0.0) soil[i] = in_soil >= 0.5 * all ? 1.0 : 0.0;
  }
  if (ranks) ranks->share(soil);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_fluid(P.phase[i])) continue;
    const double w0 = c.volume(i) * c.kernel.W(0.0);
    double all = w0, in_soil = soil[i] * w0;
    Vec<D> grad = Vec<D>::Zero();
    c.for_each_pair(i, [&](const Pair<D>& q) {
      if (soil[q.j] < 0.0) return;
      const double vw = c.volume(q.j) * q.W;
      all += vw;
      in_soil += soil[q.j] * vw;
      grad += c.volume(q.j) * (soil[q.j] - soil[i]) * q.gradW();
    });
    const double fraction = in_soil / all;
    out.soil_fraction[i] = fraction;
    out.distance[i] = H.inverse(fraction);
    const double g = grad.norm();
    if (g > 0.0) out.normal[i] = grad / g;
  }
  if (!ranks) return;
  ranks->share(out.soil_fraction), ranks->share(out.distance), ranks->share(out.normal);
}

template void locate_interface(const SphContext<2>&, const HalfSpaceFraction&,
                               MaterialInterface<2>&, const Ranks*);
template void locate_interface(const SphContext<3>&, const HalfSpaceFraction&,
                               MaterialInterface<3>&, const Ranks*);

} // namespace isph
