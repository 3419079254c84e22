#include "geom/extruded_profile.hpp"
#include <cmath>
#include <fmt/format.h>

namespace geom {

namespace {

Point minus(const Point& a, const Point& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

Point cross(const Point& a, const Point& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// Two triangles of the planar quad a b c d (in order round it), turned so that their normal
/// points along `outward` (a face's outward side is known from where it lies on the solid).
void add_quad(TriangleMesh& m, std::array<std::uint32_t, 4> q, const Point& outward) {
  const auto& v = m.vertices;
  const Point n = cross(minus(v[q[1]], v[q[0]]), minus(v[q[2]], v[q[0]]));
  if (n[0] * outward[0] + n[1] * outward[1] + n[2] * outward[2] < 0) std::swap(q[1], q[3]);
  m.faces.push_back({q[0], q[1], q[2]});
  m.faces.push_back({q[0], q[2], q[3]});
}

} // namespace

TriangleMesh extruded_profile(const std::vector<ProfilePoint>& profile, double base, int along,
                              int up, double lo, double hi) {
  if (along < 0 || along > 2 || up < 0 || up > 2 || along == up)
    throw MeshError(
        fmt::format("extruded profile: axes {} and {} are not two of 0, 1, 2", along, up));
  if (!(lo < hi)) throw MeshError("extruded profile: its extent across is empty (lo >= hi)");
  if (profile.size() < 2) throw MeshError("extruded profile: a profile needs two points or more");
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (i > 0 && !(profile[i][0] > profile[i - 1][0]))
      throw MeshError(
          fmt::format("extruded profile: point {} does not lie beyond point {}", i, i - 1));
    if (!(profile[i][1] > base))
      throw MeshError(fmt::format("extruded profile: point {} is not above the base", i));
  }
  const int across = 3 - along - up;
  const auto point = [&](double s, double u, double w) {
    Point p{0, 0, 0};
    p[along] = s;
    p[up] = u;
    p[across] = w;
    return p;
  };
  const auto axis = [](int a, double sign) {
    Point p{0, 0, 0};
    p[a] = sign;
    return p;
  };
  TriangleMesh m;
  // Vertex 4 i + k: profile point i, k & 1 on top (else on the base), k & 2 at hi (else at lo).
  for (const auto& [s, u] : profile)
    for (int k = 0; k < 4; ++k)
      m.vertices.push_back(point(s, (k & 1) ? u : base, (k & 2) ? hi : lo));
  const auto at = [](std::size_t i, int k) { return static_cast<std::uint32_t>(4 * i + k); };
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    const std::size_t j = i + 1;
    add_quad(m, {at(i, 0), at(j, 0), at(j, 1), at(i, 1)}, axis(across, -1)); // side at lo
    add_quad(m, {at(i, 2), at(j, 2), at(j, 3), at(i, 3)}, axis(across, 1));  // side at hi
    add_quad(m, {at(i, 0), at(j, 0), at(j, 2), at(i, 2)}, axis(up, -1));     // base
    // The top's outward normal points up: the profile is a graph over s.
    add_quad(m, {at(i, 1), at(j, 1), at(j, 3), at(i, 3)}, axis(up, 1));
  }
  const std::size_t last = profile.size() - 1;
  add_quad(m, {at(0, 0), at(0, 1), at(0, 3), at(0, 2)}, axis(along, -1));
  add_quad(m, {at(last, 0), at(last, 1), at(last, 3), at(last, 2)}, axis(along, 1));
  return m;
}

} // namespace geom
