/// \file seeding_test.cpp
/// Seeding of the asset scenes: regions tile the lattice (no two particles closer than 0.5 dx),
/// the wall layers cover the whole kernel support of every fluid particle, region priority.
#include "geom/mesh_seed.hpp"
#include "scene.hpp"
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <set>

namespace {

namespace fs = std::filesystem;
const fs::path scenes = fs::path(ISPH_SOURCE_DIR) / "assets" / "scenes";

using Key = std::array<long, 3>;

template <int D>
Key cell_of(const isph::Vec<D>& x, double size) {
  Key k{0, 0, 0};
  for (int a = 0; a < D; ++a)
    k[a] = static_cast<long>(std::floor(x[a] / size));
  return k;
}

/// The smallest distance between two particles (cells of side dx, neighbouring cells searched).
template <int D>
double min_pair_distance(const isph::Particles<D>& P, double dx) {
  std::map<Key, std::vector<std::size_t>> cells;
  for (std::size_t i = 0; i < P.size(); ++i)
    cells[cell_of<D>(P.x[i], dx)].push_back(i);
  double best = INFINITY;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Key c = cell_of<D>(P.x[i], dx);
    for (long a = -1; a <= 1; ++a)
      for (long b = -1; b <= 1; ++b)
        for (long e = (D == 3 ? -1 : 0); e <= (D == 3 ? 1 : 0); ++e) {
          const auto it = cells.find({c[0] + a, c[1] + b, c[2] + e});
          if (it == cells.end()) continue;
          for (std::size_t j : it->second)
            if (j != i) best = std::min(best, (P.x[i] - P.x[j]).norm());
        }
  }
  return best;
}

/// Lattice key of a point that lies on the lattice.
Key node_of(const geom::Point& p, double dx) {
  return {std::lround(p[0] / dx - 0.5), std::lround(p[1] / dx - 0.5), std::lround(p[2] / dx - 0.5)};
}

/// Empty lattice nodes within the kernel support of a fluid particle that lie behind a wall or
/// structure (the segment from the particle to the node passes through the solid): the wall is
/// then thinner than the support there. With walls that cover the support there are none; the
/// only empty nodes in reach are air on the fluid's own side.
template <int D>
std::size_t uncovered_support(const scene::Scene& sc, const isph::Particles<D>& P) {
  const double dx = sc.config.dx, support = 3.0 * sc.config.h();
  std::set<Key> solid, taken;
  for (const auto& b : sc.bodies) {
    if (b.kind != scene::Body::Kind::Wall && b.kind != scene::Body::Kind::Structure) continue;
    const auto nodes =
        b.mesh ? geom::mesh_nodes(*b.mesh, dx, D, b.section) : geom::lattice_fill(b.box, dx, D);
    for (const auto& q : nodes)
      solid.insert(node_of(q, dx));
  }
  for (std::size_t i = 0; i < P.size(); ++i) {
    taken.insert(node_of(scene::to_point<D>(P.x[i]), dx));
  }
  auto behind_solid = [&](const Key& from, const Key& to) {
    const double len = std::hypot(to[0] - from[0], to[1] - from[1], to[2] - from[2]);
    for (double t = 0.25 / len; t < 1.0; t += 0.25 / len) {
      const Key s{std::lround(from[0] + t * (to[0] - from[0])),
                  std::lround(from[1] + t * (to[1] - from[1])),
                  std::lround(from[2] + t * (to[2] - from[2]))};
      if (solid.count(s)) return true;
    }
    return false;
  };
  const long reach = static_cast<long>(std::ceil(support / dx));
  std::size_t checked = 0, missing = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!isph::is_fluid(P.phase[i])) continue;
    const Key k = node_of(scene::to_point<D>(P.x[i]), dx);
    for (long a = -reach; a <= reach; ++a)
      for (long b = -reach; b <= reach; ++b)
        for (long e = (D == 3 ? -reach : 0); e <= (D == 3 ? reach : 0); ++e) {
          if (std::hypot(a, b, e) * dx >= support) continue;
          const Key n{k[0] + a, k[1] + b, k[2] + e};
          if (taken.count(n)) continue;
          ++checked;
          missing += behind_solid(k, n);
        }
  }
  EXPECT_GT(checked, 0u);
  return missing;
}

template <int D>
void check_scene(const std::string& file, const std::vector<std::string>& sets = {}) {
  auto sc = scene::load_scene(scenes / file, sets);
  const auto P = scene::seed_particles<D>(sc);
  EXPECT_GE(min_pair_distance(P, sc.config.dx), 0.5 * sc.config.dx) << file;
  EXPECT_EQ(uncovered_support(sc, P), 0u) << file;
  EXPECT_TRUE(sc.warnings.empty()) << file << ": " << sc.warnings.front();
  // Every body got particles, each particle knows its body, and the body's phase.
  std::vector<std::size_t> count(sc.bodies.size());
  for (std::size_t i = 0; i < P.size(); ++i)
    ++count[P.body[i]];
  for (std::size_t k = 0; k < sc.bodies.size(); ++k)
    EXPECT_GT(count[k], 0u) << file << ": " << sc.bodies[k].name;
}

TEST(Seeding, Seawall2D) {
  check_scene<2>("seawall_2d.yaml");
}
TEST(Seeding, ExtendedStructure2D) {
  check_scene<2>("extended_structure_2d.yaml");
}
TEST(Seeding, Wedge2D) {
  check_scene<2>("wedge_2d.yaml");
}
TEST(Seeding, SoilHump2D) {
  check_scene<2>("soil_hump_2d.yaml");
}
TEST(Seeding, DamBreakElasticBed2D) {
  check_scene<2>("dam_break_elastic_bed_2d.yaml");
}
TEST(Seeding, Seawall3DCoarse) {
  check_scene<3>("seawall_3d.yaml", {"dx=0.02"});
}

TEST(Seeding, CoverageCheckSeesAWallThinnerThanTheSupport) {
  // At dx = 0.07 the support is 0.21 m but the flume's floor and walls are 0.1 m thick.
  auto sc = scene::load_scene(scenes / "seawall_2d.yaml", {"dx=0.07"});
  const auto P = scene::seed_particles<2>(sc);
  EXPECT_GT(uncovered_support(sc, P), 0u);
  // Seeding says so, naming the flume.
  ASSERT_EQ(sc.warnings.size(), 1u);
  EXPECT_NE(sc.warnings[0].find("bodies.1 (flume)"), std::string::npos) << sc.warnings[0];
  EXPECT_NE(sc.warnings[0].find("thinner than the support"), std::string::npos);
}

TEST(Seeding, StructureWinsOverWaterWhereTheyOverlap) {
  // The water box covers the seawall: the seawall keeps its particles, the water takes the rest.
  auto sc =
      scene::load_scene(scenes / "seawall_2d.yaml", {"bodies.2.box={lo: [0, 0], hi: [1.6, 0.3]}"});
  const auto P = scene::seed_particles<2>(sc);
  std::size_t wall = 0, water = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    wall += P.body[i] == 0;
    water += P.body[i] == 2;
  }
  EXPECT_EQ(wall, 200u); // the trapezoid's 0.02 m^2 at dx = 0.01
  EXPECT_EQ(water, 160 * 30 - 200u);
}

} // namespace
