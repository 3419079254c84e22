#include "isph/core/seeding.hpp"
#include <cmath>

namespace isph {

Phase seeded_phase(Region region, const SimulationConfig& c) {
  switch (region) {
  case Region::Water:
    return Phase::Water;
  case Region::Soil:
    return c.soil.model == SoilModel::Elastic ? Phase::ElasticSoil : Phase::Soil;
  case Region::Wall:
    return Phase::Wall;
  case Region::Structure:
    return Phase::Structure;
  }
  return Phase::Water;
}

double seeded_density(Region region, const SimulationConfig& c) {
  return region == Region::Soil ? c.soil.density : c.water.density;
}

std::array<double, 3> standard_gravity(int dim) {
  return dim == 2 ? std::array<double, 3>{0, -9.81, 0} : std::array<double, 3>{0, 0, -9.81};
}

int wall_layers(const SimulationConfig& c) {
  return static_cast<int>(std::ceil(c.support() / c.dx - 1e-9));
}

void set_default_domain(SimulationConfig& c, const std::array<double, 3>& lo,
                        const std::array<double, 3>& hi) {
  const int up = c.vertical_axis();
  const bool splash_high = c.up_is_high();
  for (int a = 0; a < c.dim; ++a) {
    const double room = a == up ? hi[a] - lo[a] : 0.0;
    c.domain_lo[a] = lo[a] - c.support() - (splash_high ? 0.0 : room);
    c.domain_hi[a] = hi[a] + c.support() + (splash_high ? room : 0.0);
  }
}

} // namespace isph
