#pragma once
/// \file seeding.hpp
/// The physics a seeder asks for (apps/scene fills the regions of a scene on a lattice): what a
/// region's particles are, the density they carry, how many wall layers cover the kernel support
/// and the domain a scene without one runs in.
#include "isph/core/config.hpp"
#include "isph/core/types.hpp"

namespace isph {

/// What a region of a scene is filled with.
enum class Region { Water, Soil, Wall, Structure };

/// The phase of a region's particles: soil flows (Bingham, Newtonian) or is elastic by the soil
/// model.
Phase seeded_phase(Region region, const SimulationConfig& c);

/// The rest density a region's particles carry: the soil's for soil, the water's for the rest.
/// Walls and structures stand in for water in the kernel sums; a structure's own density enters
/// its mass properties only (rigid.hpp).
double seeded_density(Region region, const SimulationConfig& c);

/// Gravity where a case gives none: 9.81 m/s^2 down the last axis.
std::array<double, 3> standard_gravity(int dim);

/// The wall layers that cover the kernel support next to the fluid: ceil(support / dx).
int wall_layers(const SimulationConfig& c);

/// The domain of a scene that gives none, from the particles' bounding box [lo, hi]: a kernel
/// support of margin on every side, and as much room again as the scene is tall on the side
/// gravity points away from, for splashes. Written into c.domain_lo and c.domain_hi.
void set_default_domain(SimulationConfig& c, const std::array<double, 3>& lo,
                        const std::array<double, 3>& hi);

} // namespace isph
