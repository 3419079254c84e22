#include "surface.hpp"
#include <mutex>
#include <openvdb/openvdb.h>
#include <openvdb/tools/ParticlesToLevelSet.h>
#include <openvdb/tools/VolumeToMesh.h>

namespace render {

namespace {

/// The particles as ParticlesToLevelSet reads them: positions and one radius.
struct Spheres {
  using PosType = openvdb::Vec3R;
  const std::vector<std::array<double, 3>>& x;
  double radius;
  std::size_t size() const { return x.size(); }
  void getPos(std::size_t n, openvdb::Vec3R& p) const { p = {x[n][0], x[n][1], x[n][2]}; }
  void getPosRad(std::size_t n, openvdb::Vec3R& p, openvdb::Real& r) const {
    getPos(n, p);
    r = radius;
  }
};

} // namespace

geom::TriangleMesh particle_surface(const std::vector<std::array<double, 3>>& x, double dx) {
  geom::TriangleMesh mesh;
  if (x.empty()) return mesh;
  static std::once_flag started;
  std::call_once(started, [] { openvdb::initialize(); });
  // Voxels of half a spacing (a bed one particle thick stays whole), a band of 3 voxels each side.
  auto grid = openvdb::createLevelSet<openvdb::FloatGrid>(0.5 * dx, 3.0);
  openvdb::tools::ParticlesToLevelSet<openvdb::FloatGrid> raster(*grid);
  raster.rasterizeSpheres(Spheres{x, dx});
  raster.finalize(true);
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
  openvdb::tools::volumeToMesh(*grid, points, triangles, quads, 0.0, 0.0);
  mesh.vertices.reserve(points.size());
  for (const auto& p : points)
    mesh.vertices.push_back({p[0], p[1], p[2]});
  mesh.faces.reserve(triangles.size() + 2 * quads.size());
  for (const auto& t : triangles)
    mesh.faces.push_back({t[0], t[1], t[2]});
  for (const auto& q : quads) {
    mesh.faces.push_back({q[0], q[1], q[2]});
    mesh.faces.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

} // namespace render
