#pragma once
/// \file surface.hpp
/// The surface of a phase's particles in 3D (the water's free surface, the soil's bed), as a
/// triangle mesh the renderer draws in place of the particles' spheres.
#include "geom/mesh.hpp"
#include <array>
#include <vector>

namespace render {

/// The surface around particles at `x` of spacing `dx`: OpenVDB rasterises a sphere of radius dx
/// at each particle into a narrow-band level set on voxels of dx / 2 (ParticlesToLevelSet: the
/// union's signed distance) and meshes its zero level (volumeToMesh; quads split into
/// triangles). The surface stands 0.85 dx beyond the outermost particles' centres (measured on a
/// block), 0.35 dx outside the fluid's volume: a smooth skin, not a measurement (eroding it by a
/// spacing with LevelSetFilter::offset cost 4 times the rest; meshing a lower level gives the
/// union of smaller spheres, bumpy). Empty for no particles.
geom::TriangleMesh particle_surface(const std::vector<std::array<double, 3>>& x, double dx);

} // namespace render
