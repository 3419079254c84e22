#include "geom/mesh_seed.hpp"
#include "geom/mesh_check.hpp"
#include <cmath>

namespace geom {

namespace {

/// The lattice nodes of one line (fixed other coordinates `base`, running along `axis`) that lie
/// between crossings 0-1, 2-3, ... of the surface, optionally only those within `shell` of it.
template <class Solid>
void fill_line(const Solid& solid, const std::vector<double>& cross, Point base, int axis,
               double dx, double shell, std::vector<Point>& out) {
  for (std::size_t c = 0; c + 1 < cross.size(); c += 2) {
    const auto [first, last] = node_range(cross[c], cross[c + 1], dx);
    for (long k = first; k <= last; ++k) {
      base[axis] = (k + 0.5) * dx;
      if (shell <= 0.0 || solid.distance(base) <= shell) out.push_back(base);
    }
  }
}

} // namespace

std::vector<Point> mesh_nodes(const TriangleMesh& m, double dx, int dim, double z0, double shell) {
  const Box b = bounding_box(m);
  // Plain variables, not structured bindings: OpenMP regions below use them (clang 14 cannot).
  const auto is = node_range(b.lo[0], b.hi[0], dx), js = node_range(b.lo[1], b.hi[1], dx);
  const long i0 = is.first, i1 = is.second, j0 = js.first, j1 = js.second;
  // One scan line per row (2D, along x) or per column (3D, along z); lines are filled in parallel
  // and concatenated in order, so the result does not depend on the thread count.
  const long ni = i1 - i0 + 1, nj = j1 - j0 + 1;
  if (ni <= 0 || nj <= 0) return {};
  std::vector<std::vector<Point>> lines;
  if (dim == 2) {
    const MeshSection section(m, z0);
    lines.resize(nj);
#pragma omp parallel for schedule(dynamic, 4)
    for (long j = 0; j < nj; ++j) {
      const double y = (j0 + j + 0.5) * dx;
      fill_line(section, section.crossings(y), Point{0, y, 0}, 0, dx, shell, lines[j]);
    }
  } else {
    const MeshSolid solid(m);
    lines.resize(ni * nj);
#pragma omp parallel for schedule(dynamic, 16)
    for (long c = 0; c < ni * nj; ++c) {
      const double x = (i0 + c % ni + 0.5) * dx, y = (j0 + c / ni + 0.5) * dx;
      fill_line(solid, solid.crossings(x, y, dx), Point{x, y, 0}, 2, dx, shell, lines[c]);
    }
  }
  std::size_t total = 0;
  for (const auto& l : lines)
    total += l.size();
  std::vector<Point> out;
  out.reserve(total);
  for (const auto& l : lines)
    out.insert(out.end(), l.begin(), l.end());
  return out;
}

} // namespace geom
