#include "geom/mesh_seed.hpp"
#include "geom/wall_coverage.hpp"
#include "isph/core/lattice_case.hpp"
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
  isph::LatticeCase<D> lattice(c);
  if (s.domain_given) lattice.domain(c.domain_lo, c.domain_hi);
  using K = Body::Kind;
  for (const auto& b : s.bodies) {
    const auto region = b.kind == K::Water       ? isph::Region::Water
                        : b.kind == K::Soil      ? isph::Region::Soil
                        : b.kind == K::Structure ? isph::Region::Structure
                                                 : isph::Region::Wall;
    isph::Vec<D> v;
    for (int a = 0; a < D; ++a)
      v[a] = b.velocity[a];
    if (b.kind == K::Container)
      lattice.container(b.box, b.open_top);
    else if (!b.mesh)
      lattice.box(region, b.box, v);
    else if (b.kind != K::Wall)
      lattice.region(region, geom::mesh_nodes(*b.mesh, c.dx, D, b.section), v);
    else // a wall mesh: only the layers on its solid side that cover the kernel support
      lattice.region(region,
                     geom::mesh_nodes(*b.mesh, c.dx, D, b.section, isph::wall_layers(c) * c.dx), v,
                     geom::mesh_nodes(*b.mesh, c.dx, D, b.section));
  }
  isph::SeededCase<D> seeded;
  try {
    seeded = lattice.build();
  } catch (const isph::ConfigError& e) {
    throw SceneError(fmt::format("{}: {}: {}", s.file.string(), e.key(), e.why()));
  }
  c = seeded.config;
  warn_thin_walls(s, seeded.particles, c.support());
  return std::move(seeded.particles);
}

template isph::Particles<2> seed_particles<2>(Scene&);
template isph::Particles<3> seed_particles<3>(Scene&);

} // namespace scene
