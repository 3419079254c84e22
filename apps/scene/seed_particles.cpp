#include "geom/mesh_seed.hpp"
#include "geom/wall_coverage.hpp"
#include "isph/core/seeding.hpp"
#include "scene.hpp"
#include <cmath>
#include <fmt/format.h>

namespace scene {

namespace {

/// A warning for every wall, container or structure thinner than the kernel support next to the
/// fluid (its far side inside the support of a fluid particle): the fluid there lacks neighbours.
template <int D>
void warn_thin_walls(Scene& s, const isph::Particles<D>& P, double radius) {
  std::vector<geom::Point> fluid;
  std::vector<std::vector<geom::Point>> solid(s.bodies.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    (isph::is_fluid(P.phase[i]) ? fluid : solid[P.body[i]]).push_back(to_point<D>(P.x[i]));
  }
  const auto thin = geom::thin_wall_counts(fluid, solid, s.config.dx, D, radius);
  for (std::size_t k = 0; k < thin.size(); ++k)
    if (thin[k] > 0)
      s.warnings.push_back(fmt::format(
          "{}: bodies.{} ({}): {} fluid particles have the far side of this body within their "
          "kernel support ({:.4g} m): it is thinner than the support at dx = {} m, or the fluid "
          "reaches over its edge; thicken it or refine dx",
          s.file.string(), k, s.bodies[k].name, thin[k], radius, s.config.dx));
}

} // namespace

template <int D>
isph::Particles<D> seed_particles(Scene& s) {
  auto& c = s.config;
  const double dx = c.dx;
  const int layers = isph::wall_layers(c);
  geom::LatticeOccupancy taken(dx, D);
  isph::Particles<D> P;
  auto add = [&](const std::vector<geom::Point>& pts, isph::Region region,
                 const std::array<double, 3>& vel, std::size_t body) {
    const isph::Phase ph = isph::seeded_phase(region, c);
    const double rho = isph::seeded_density(region, c);
    taken.reserve(pts.size());
    for (const auto& q : pts) {
      if (!taken.claim(q)) continue;
      isph::Vec<D> x, v;
      for (int a = 0; a < D; ++a) {
        x[a] = q[a];
        v[a] = vel[a];
      }
      P.add(x, v, rho * std::pow(dx, D), rho, ph, static_cast<std::uint16_t>(body));
    }
  };
  // A container's open top is the side gravity points away from.
  const geom::OpenSide top{c.vertical_axis(), c.gravity[c.vertical_axis()] <= 0.0};
  // Region priority: structures, then walls and containers, then soil, then water; within a
  // class the scene's order. A later region never takes a node of an earlier one.
  using K = Body::Kind;
  for (const K pass : {K::Structure, K::Wall, K::Soil, K::Water})
    for (std::size_t k = 0; k < s.bodies.size(); ++k) {
      const auto& b = s.bodies[k];
      const K kind = b.kind == K::Container ? K::Wall : b.kind;
      if (kind != pass) continue;
      std::vector<geom::Point> nodes;
      if (b.kind == K::Container)
        nodes = geom::container_walls(b.box, dx, layers, D, b.open_top ? top : geom::OpenSide{});
      else if (!b.mesh)
        nodes = geom::lattice_fill(b.box, dx, D);
      else // a wall mesh: only the layers on its solid side that cover the kernel support
        nodes = geom::mesh_nodes(*b.mesh, dx, D, b.section, kind == K::Wall ? layers * dx : 0.0);
      const auto region = kind == K::Water  ? isph::Region::Water
                          : kind == K::Soil ? isph::Region::Soil
                          : kind == K::Wall ? isph::Region::Wall
                                            : isph::Region::Structure;
      add(nodes, region, b.velocity, k);
    }
  if (P.size() == 0)
    throw SceneError(
        fmt::format("{}: the bodies hold no particles at dx = {} m", s.file.string(), dx));
  warn_thin_walls(s, P, c.support());

  if (!s.domain_given) {
    std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (int a = 0; a < D; ++a) {
      lo[a] = 1e300, hi[a] = -1e300;
      for (const auto& x : P.x) {
        lo[a] = std::min(lo[a], x[a]);
        hi[a] = std::max(hi[a], x[a]);
      }
    }
    isph::set_default_domain(c, lo, hi);
  }
  for (std::size_t i = 0; i < P.size(); ++i) {
    bool inside = true;
    for (int a = 0; a < D; ++a)
      inside = inside && P.x[i][a] >= c.domain_lo[a] && P.x[i][a] <= c.domain_hi[a];
    if (!inside)
      throw SceneError(fmt::format(
          "{}: domain: bodies reach outside the domain; enlarge domain.lo/hi", s.file.string()));
  }
  return P;
}

template isph::Particles<2> seed_particles<2>(Scene&);
template isph::Particles<3> seed_particles<3>(Scene&);

} // namespace scene
