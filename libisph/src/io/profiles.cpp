#include "isph/io/profiles.hpp"
#include <algorithm>
#include <cmath>
#include <limits>

namespace isph {

namespace {
/// Top of the column of sorted heights followed up from the lowest until a gap above `gap`.
double column_top(std::vector<double>& y, double gap) {
  if (y.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(y.begin(), y.end());
  std::size_t k = 0;
  while (k + 1 < y.size() && y[k + 1] - y[k] <= gap)
    ++k;
  return y[k];
}

/// height_profile() over n particles, position(i, axis) and phase(i) given.
template <class Position, class PhaseOf>
HeightProfile profile_of(std::size_t count, Position position, PhaseOf phase, double x_lo,
                         double x_hi, double bin, double dx, int up) {
  HeightProfile h;
  h.x_lo = x_lo;
  h.bin = bin;
  const std::size_t n = static_cast<std::size_t>(std::max(1.0, std::ceil((x_hi - x_lo) / bin)));
  std::vector<std::vector<double>> fluid(n), soil(n), water(n);
  for (std::size_t i = 0; i < count; ++i) {
    if (!is_fluid(phase(i))) continue;
    const double u = (position(i, 0) - x_lo) / bin;
    if (!(u >= 0 && u < double(n))) continue;
    const auto b = static_cast<std::size_t>(u);
    fluid[b].push_back(position(i, up));
    (phase(i) == Phase::Soil ? soil : water)[b].push_back(position(i, up));
  }
  h.surface.resize(n);
  h.bed.resize(n);
  h.water.assign(n, 0);
  h.soil.resize(n);
  h.base.assign(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t b = 0; b < n; ++b) {
    h.soil[b] = static_cast<int>(soil[b].size());
    if (!fluid[b].empty())
      h.base[b] = *std::min_element(fluid[b].begin(), fluid[b].end()) - 0.5 * dx;
    h.surface[b] = column_top(fluid[b], 2 * dx) + 0.5 * dx;
    h.bed[b] = column_top(soil[b], 2 * dx) + 0.5 * dx;
    for (double y : water[b])
      h.water[b] += y <= h.surface[b];
  }
  return h;
}
} // namespace

template <int D>
HeightProfile height_profile(const Particles<D>& P, double x_lo, double x_hi, double bin, double dx,
                             int up) {
  return profile_of(
      P.size(), [&](std::size_t i, int a) { return P.x[i][a]; },
      [&](std::size_t i) { return P.phase[i]; }, x_lo, x_hi, bin, dx, up);
}

HeightProfile height_profile(const FrameData& f, double x_lo, double x_hi, double bin, double dx,
                             int up) {
  return profile_of(
      f.x.size(), [&](std::size_t i, int a) { return f.x[i][a]; },
      [&](std::size_t i) { return static_cast<Phase>(f.phase[i]); }, x_lo, x_hi, bin, dx, up);
}

double front_position(const HeightProfile& h, double dx) {
  const auto deep = [&](std::size_t b) {
    return h.water[b] > 0 && h.surface[b] - (std::isnan(h.bed[b]) ? h.base[b] : h.bed[b]) >= dx;
  };
  for (std::size_t b = h.surface.size(); b-- > 1;)
    if (deep(b) && deep(b - 1)) return h.x_lo + (b + 1) * h.bin;
  return h.x_lo;
}

namespace {
/// Eroded and deposited area and largest depth of the drops drop(b) over bins 0..n-1 of width bin
/// (NaN: the bin is left out).
template <class Drop>
BedChange change_of(std::size_t n, double bin, Drop drop) {
  BedChange c;
  for (std::size_t b = 0; b < n; ++b) {
    const double d = drop(b);
    if (std::isnan(d)) continue;
    if (d > 0)
      c.eroded += d * bin;
    else
      c.deposited -= d * bin;
    c.max_depth = std::max(c.max_depth, d);
  }
  return c;
}
} // namespace

BedChange bed_change(const HeightProfile& initial, const HeightProfile& now) {
  return change_of(std::min(initial.bed.size(), now.bed.size()), now.bin,
                   [&](std::size_t b) { return initial.bed[b] - now.bed[b]; });
}

BedChange soil_loss(const HeightProfile& initial, const HeightProfile& now) {
  return change_of(std::min(initial.soil.size(), now.soil.size()), now.bin, [&](std::size_t b) {
    if (initial.soil[b] == 0) return std::numeric_limits<double>::quiet_NaN();
    const double thickness = initial.bed[b] - initial.base[b];
    return thickness * (initial.soil[b] - now.soil[b]) / initial.soil[b];
  });
}

template HeightProfile height_profile<2>(const Particles<2>&, double, double, double, double, int);
template HeightProfile height_profile<3>(const Particles<3>&, double, double, double, double, int);

} // namespace isph
