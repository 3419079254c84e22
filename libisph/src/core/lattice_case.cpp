#include "isph/core/lattice_case.hpp"
#include <cmath>
#include <fmt/format.h>

namespace isph {

template <int D>
LatticeCase<D>::LatticeCase(double dx) {
  config_.dim = D;
  config_.dx = dx;
  config_.gravity = standard_gravity(D);
}

template <int D>
int LatticeCase<D>::add(Pending region) {
  regions_.push_back(std::move(region));
  return static_cast<int>(regions_.size()) - 1;
}

template <int D>
int LatticeCase<D>::region(Region region, std::vector<geom::Point> nodes, const Vec<D>& velocity,
                           std::vector<geom::Point> inside) {
  return add({region, velocity, std::move(nodes), std::move(inside)});
}

template <int D>
int LatticeCase<D>::box(Region region, const geom::Box& box, const Vec<D>& velocity) {
  return add({region, velocity, {}, {}, Pending::Shape::Box, box});
}

template <int D>
int LatticeCase<D>::container(const geom::Box& inner, bool open_top) {
  return add({Region::Wall, Vec<D>::Zero(), {}, {}, Pending::Shape::Container, inner, open_top});
}

template <int D>
std::vector<geom::Point> LatticeCase<D>::laid_nodes(const Pending& r,
                                                    const SimulationConfig& c) const {
  if (r.shape == Pending::Shape::Box) return geom::lattice_fill(r.box, c.dx, D);
  const geom::OpenSide top{c.vertical_axis(), c.up_is_high()};
  return geom::container_walls(r.box, c.dx, wall_layers(c), D, r.open_top ? top : geom::OpenSide{});
}

template <int D>
int LatticeCase<D>::free_structure(const geom::Box& box, const Vec<D>& velocity) {
  const int body = this->box(Region::Structure, box, velocity);
  config_.free_bodies.push_back(body);
  return body;
}

template <int D>
void LatticeCase<D>::domain(const std::array<double, 3>& lo, const std::array<double, 3>& hi) {
  config_.domain_lo = lo;
  config_.domain_hi = hi;
  domain_given_ = true;
}

template <int D>
SeededCase<D> LatticeCase<D>::build() const {
  SeededCase<D> out{config_, {}};
  const auto& c = out.config;
  auto& P = out.particles;
  geom::LatticeOccupancy taken(c.dx, D);
  for (const Region pass : {Region::Structure, Region::Wall, Region::Soil, Region::Water})
    for (std::size_t k = 0; k < regions_.size(); ++k) {
      const Pending& r = regions_[k];
      if (r.region != pass) continue;
      const Phase phase = seeded_phase(r.region, c);
      const double rho = seeded_density(r.region, c);
      // A region given by its nodes is read where it lies (a mesh's may be millions).
      const bool given = r.shape == Pending::Shape::Nodes;
      const std::vector<geom::Point> laid = given ? std::vector<geom::Point>{} : laid_nodes(r, c);
      const std::vector<geom::Point>& nodes = given ? r.nodes : laid;
      taken.reserve(nodes.size());
      for (const auto& q : nodes) {
        if (!taken.claim(q)) continue;
        Vec<D> x;
        for (int a = 0; a < D; ++a)
          x[a] = q[a];
        P.add(x, r.velocity, rho * std::pow(c.dx, D), rho, phase, static_cast<std::uint16_t>(k));
      }
      for (const auto& q : r.inside)
        taken.claim(q);
    }
  if (P.size() == 0)
    throw ConfigError("bodies", fmt::format("hold no particles at dx = {} m", c.dx));
  if (!domain_given_) {
    std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (int a = 0; a < D; ++a) {
      lo[a] = 1e300, hi[a] = -1e300;
      for (const auto& x : P.x) {
        lo[a] = std::min(lo[a], x[a]);
        hi[a] = std::max(hi[a], x[a]);
      }
    }
    set_default_domain(out.config, lo, hi);
  }
  for (const auto& x : P.x)
    for (int a = 0; a < D; ++a)
      if (!(x[a] >= c.domain_lo[a] && x[a] <= c.domain_hi[a]))
        throw ConfigError("domain", "bodies reach outside the domain; enlarge domain.lo/hi");
  return out;
}

template class LatticeCase<2>;
template class LatticeCase<3>;

} // namespace isph
