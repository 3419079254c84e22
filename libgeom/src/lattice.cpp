#include "geom/lattice.hpp"
#include <cmath>
#include <tuple>

namespace geom {

namespace {
/// Index k of the lattice node (k + 1/2) dx nearest to coordinate x.
long node_index(double x, double dx) {
  return std::lround(x / dx - 0.5);
}
} // namespace

std::pair<long, long> node_range(double lo, double hi, double dx) {
  return {static_cast<long>(std::ceil(lo / dx - 0.5 - 1e-9)),
          static_cast<long>(std::ceil(hi / dx - 0.5 - 1e-9)) - 1};
}

std::vector<Point> lattice_fill(const Box& box, double dx, int dim) {
  std::array<long, 3> first{0, 0, 0}, last{0, 0, 0};
  for (int a = 0; a < dim; ++a)
    std::tie(first[a], last[a]) = node_range(box.lo[a], box.hi[a], dx);
  std::vector<Point> out;
  for (long k = first[2]; k <= last[2]; ++k)
    for (long j = first[1]; j <= last[1]; ++j)
      for (long i = first[0]; i <= last[0]; ++i)
        out.push_back({(i + 0.5) * dx, (j + 0.5) * dx, dim == 3 ? (k + 0.5) * dx : 0.0});
  return out;
}

std::vector<Point> container_walls(const Box& inner, double dx, int layers, int dim,
                                   OpenSide open) {
  const double t = layers * dx;
  Box outer = inner;
  for (int a = 0; a < dim; ++a) {
    outer.lo[a] -= (a == open.axis && !open.high) ? 0.0 : t;
    outer.hi[a] += (a == open.axis && open.high) ? 0.0 : t;
  }
  std::vector<Point> out;
  for (const Point& p : lattice_fill(outer, dx, dim)) {
    bool inside = true;
    for (int a = 0; a < dim; ++a)
      inside = inside && p[a] >= inner.lo[a] && p[a] < inner.hi[a];
    if (!inside) out.push_back(p);
  }
  return out;
}

bool LatticeOccupancy::claim(const Point& p) {
  std::uint64_t key = 0;
  for (int a = 0; a < dim_; ++a)
    key |= (static_cast<std::uint64_t>(node_index(p[a], dx_) + (1L << 20)) & 0x1FFFFF) << (21 * a);
  return taken_.insert(key).second;
}

} // namespace geom
