// The 3D surfaces the renderer draws instead of spheres (OpenVDB): where they stand, that they
// are closed, that a bed one particle thick stays whole; and the region a camera frames.
#include "legend.hpp"
#include "renderer.hpp"
#include "surface.hpp"
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <map>

namespace {

/// Particles on a lattice of spacing dx filling n[0] x n[1] x n[2] cells from the origin.
std::vector<std::array<double, 3>> block(std::array<int, 3> n, double dx) {
  std::vector<std::array<double, 3>> x;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k)
        x.push_back({(i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx});
  return x;
}

/// How many faces share each edge (unordered vertex pair).
std::map<std::pair<std::uint32_t, std::uint32_t>, int> edge_use(const geom::TriangleMesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> use;
  for (const auto& f : m.faces)
    for (int k = 0; k < 3; ++k)
      ++use[std::minmax(f[k], f[(k + 1) % 3])];
  return use;
}

} // namespace

TEST(ParticleSurface, HoldsABlockWithinHalfASpacingAndIsClosed) {
  const double dx = 0.02;
  const auto x = block({20, 10, 8}, dx);
  const auto m = render::particle_surface(x, dx);
  ASSERT_GT(m.faces.size(), 100u);
  // The outermost centres are at dx/2 and (n - 1/2) dx, the fluid's volume half a spacing
  // beyond them (0 and n dx): the surface holds the volume and stands at most half a spacing
  // outside it (measured: 0.85 dx beyond the centres).
  const std::array<int, 3> n{20, 10, 8};
  for (int a = 0; a < 3; ++a) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& v : m.vertices)
      lo = std::min(lo, v[a]), hi = std::max(hi, v[a]);
    EXPECT_LT(lo, 0.0) << "axis " << a;
    EXPECT_GT(lo, -0.5 * dx) << "axis " << a;
    EXPECT_GT(hi, n[a] * dx) << "axis " << a;
    EXPECT_LT(hi, (n[a] + 0.5) * dx) << "axis " << a;
  }
  // Closed: every edge is shared by exactly two triangles.
  for (const auto& [edge, faces] : edge_use(m))
    ASSERT_EQ(faces, 2) << "edge " << edge.first << "-" << edge.second;
}

TEST(ParticleSurface, BedOneParticleThickStaysWhole) {
  const double dx = 0.04;
  const auto x = block({50, 5, 1}, dx);
  const auto m = render::particle_surface(x, dx);
  ASSERT_FALSE(m.faces.empty());
  for (const auto& [edge, faces] : edge_use(m))
    ASSERT_EQ(faces, 2);
  // One sheet over the whole bed: the surface is above every particle (no hole through it).
  for (int i = 0; i < 50; ++i) {
    const double cx = (i + 0.5) * dx;
    bool above = false;
    for (const auto& v : m.vertices)
      above = above || (std::abs(v[0] - cx) < 0.5 * dx && v[2] > 0.5 * dx + 0.5 * dx);
    EXPECT_TRUE(above) << "no surface over particle column " << i;
  }
  EXPECT_TRUE(render::particle_surface({}, dx).faces.empty());
}

TEST(FlowView, FramesTheFlowNotTheWallsAboveItNorItsSpray) {
  // A flume: walls 1 m high from x = 0 to 2; water 0.2 m deep over it, one drop of spray at
  // 0.9 m.
  isph::FrameData f;
  const auto add = [&](double x, double y, isph::Phase ph) {
    f.x.push_back({x, y, 0.0});
    f.phase.push_back(static_cast<int>(ph));
  };
  for (int k = 0; k <= 50; ++k) {
    add(0.0, 0.02 * k, isph::Phase::Wall);
    add(2.0, 0.02 * k, isph::Phase::Wall);
  }
  for (int i = 1; i < 100; ++i)
    for (int j = 0; j < 10; ++j)
      add(0.02 * i, 0.01 + 0.02 * j, isph::Phase::Water);
  add(1.0, 0.9, isph::Phase::Water);
  const render::View v = render::flow_view(f, render::flow_top(f, false), true);
  EXPECT_FALSE(v.three_d);
  EXPECT_DOUBLE_EQ(v.lo[0], 0.0); // the flume across
  EXPECT_DOUBLE_EQ(v.hi[0], 2.0);
  EXPECT_DOUBLE_EQ(v.lo[1], 0.0);
  EXPECT_NEAR(v.hi[1], 0.19, 1e-12); // the water's top, not the spray nor the walls
  // Without the walls drawn, across is the water's extent.
  const render::View water = render::flow_view(f, render::flow_top(f, false), false);
  EXPECT_NEAR(water.lo[0], 0.02, 1e-12);
  EXPECT_NEAR(water.hi[0], 1.98, 1e-12);
  // A structure standing higher than the water is framed whole.
  add(1.5, 0.5, isph::Phase::Structure);
  EXPECT_NEAR(render::flow_top(f, false), 0.5, 1e-12);
}

TEST(Legend, ListsThePhasesShown) {
  isph::FrameData f;
  f.x = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  f.phase = {static_cast<int>(isph::Phase::Water), static_cast<int>(isph::Phase::Wall),
             static_cast<int>(isph::Phase::Structure)};
  render::Style s;
  EXPECT_EQ(render::phases_shown({&f}, s), (std::vector<int>{0, 1, 3}));
  s.walls = false;
  EXPECT_EQ(render::phases_shown({&f}, s), (std::vector<int>{0, 3}));
}
