#include "seed.hpp"
#include "geom/mass_properties.hpp"
#include "geom/mesh_check.hpp"
#include "isph/core/seconds_since.hpp"
#include "isph/io/output.hpp"
#include "run.hpp"
#include "scene.hpp"
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <fstream>

namespace app {

namespace fs = std::filesystem;

namespace {

/// |a - b| relative to `scale`, for the geometry-against-particles comparison.
double rel(double a, double b, double scale) {
  return scale > 0 ? std::abs(a - b) / scale : 0.0;
}

/// Rigid-body properties of structure `b` from its geometry (mesh or box; in 2D the section per
/// metre of depth) and from its particles, side by side.
std::string body_properties(const scene::Body& b, const std::vector<geom::Point>& x, int dim,
                            double dx, double density) {
  geom::TriangleMesh mesh = b.mesh ? *b.mesh : geom::box_mesh(b.box);
  geom::MassProperties exact;
  if (dim == 2) {
    if (!b.mesh) {
      auto box = b.box;
      box.lo[2] = -1.0, box.hi[2] = 1.0; // a prism through the section plane
      mesh = geom::box_mesh(box);
    }
    exact = geom::section_mass_properties(geom::MeshSection(mesh, b.section).polygons(), density);
  } else {
    exact = geom::mesh_mass_properties(mesh, density);
  }
  const auto lattice = geom::particle_mass_properties(x, dx, dim, density);
  const char* per = dim == 2 ? " per m of depth" : "";
  const int inertia_axes = dim == 2 ? 1 : 3; // 2D bodies turn about z only
  std::string s = fmt::format("  {} (structure, {} kg/m^3){}:\n", b.name, density, per);
  // Differences relative to the value for volume and mass, to the body's size for the centre and
  // to the largest principal-axis inertia for the inertia tensor (off-diagonal terms may be 0).
  s += fmt::format("    {:<22}{:>16}{:>16}{:>10}\n", "", "geometry", "particles", "diff");
  auto row = [&](const std::string& what, double g, double p, double scale) {
    s += fmt::format("    {:<22}{:>16.6g}{:>16.6g}{:>9.2f}%\n", what, g, p, 100 * rel(p, g, scale));
  };
  row(dim == 2 ? "area [m^2]" : "volume [m^3]", exact.volume, lattice.volume, exact.volume);
  row(dim == 2 ? "mass [kg/m]" : "mass [kg]", exact.mass, lattice.mass, exact.mass);
  const auto box = geom::bounding_box(mesh);
  double size = 0.0, inertia = 0.0;
  for (int a = 0; a < dim; ++a)
    size = std::max(size, box.hi[a] - box.lo[a]);
  for (int a = 0; a < 3; ++a)
    inertia = std::max(inertia, std::abs(exact.inertia[4 * a]));
  const char* axis = "xyz";
  for (int a = 0; a < dim; ++a)
    row(fmt::format("centre {} [m]", axis[a]), exact.centre[a], lattice.centre[a], size);
  for (int a = 3 - inertia_axes; a < 3; ++a)
    for (int c = a; c < 3; ++c)
      row(fmt::format("inertia {}{} [kg m^2{}]", axis[a], axis[c], dim == 2 ? "/m" : ""),
          exact.inertia[3 * a + c], lattice.inertia[3 * a + c], inertia);
  return s;
}

template <int D>
std::string seed_dim(scene::Scene& sc, const fs::path& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto P = scene::seed_particles<D>(sc);
  const double seconds = isph::seconds_since(t0);
  const auto& c = sc.config;
  fs::create_directories(out);
  {
    std::ofstream f(out / "scene.yaml");
    f << "# scene as seeded (overrides applied), from " << sc.file.string() << "\n"
      << sc.resolved_yaml;
  }
  {
    isph::FrameWriter frames(out);
    frames.write(P, 0.0);
  }
  // Particles of each body, positions as lattice points.
  std::vector<std::vector<geom::Point>> at(sc.bodies.size());
  for (std::size_t i = 0; i < P.size(); ++i) {
    at[P.body[i]].push_back(scene::to_point<D>(P.x[i]));
  }
  const double cell = std::pow(c.dx, D);
  const char* unit = D == 2 ? "kg/m" : "kg";
  std::string s =
      fmt::format("{}: {}D, dx = {} m, {} particles seeded in {:.3f} s ({:.3g} per s)\n",
                  sc.file.string(), D, c.dx, P.size(), seconds, P.size() / seconds);
  for (const auto& note : sc.notes)
    s += fmt::format("{}\n", note);
  for (const auto& w : sc.warnings)
    s += fmt::format("warning: {}\n", w);
  s += "regions (priority structure > wall, container > soil > water):\n";
  for (std::size_t k = 0; k < sc.bodies.size(); ++k) {
    const auto& b = sc.bodies[k];
    s += fmt::format("  {:>3} {:<20} {:<10} {:>10} particles  {}\n", k, b.name,
                     isph::word_of(b.kind), at[k].size(),
                     !b.mesh               ? std::string("box")
                     : b.mesh_file.empty() ? std::string("bed profile")
                                           : b.mesh_file.string());
  }
  s += "materials:\n";
  using K = scene::Body::Kind;
  for (const auto& [name, kinds, density] :
       {std::tuple{"water", std::vector{K::Water}, c.water.density},
        {"soil", std::vector{K::Soil}, c.soil.density},
        {"structure", std::vector{K::Structure}, c.structure.density},
        {"wall", std::vector{K::Wall, K::Container}, 0.0}}) {
    std::size_t n = 0;
    for (std::size_t k = 0; k < sc.bodies.size(); ++k)
      if (std::find(kinds.begin(), kinds.end(), sc.bodies[k].kind) != kinds.end())
        n += at[k].size();
    if (n == 0) continue;
    if (density > 0)
      s += fmt::format("  {:<10} {:>10} particles  {:>12.6g} {} ({} kg/m^3)\n", name, n,
                       n * cell * density, unit, density);
    else
      s += fmt::format("  {:<10} {:>10} particles  (fixed boundary)\n", name, n);
  }
  bool any = false;
  for (std::size_t k = 0; k < sc.bodies.size(); ++k)
    if (sc.bodies[k].kind == K::Structure) {
      if (!any) s += "rigid-body properties (about the centre of mass):\n";
      any = true;
      s += body_properties(sc.bodies[k], at[k], D, c.dx, c.structure.density);
    }
  const auto tmp = out / "summary.txt.tmp";
  std::ofstream(tmp) << s;
  fs::rename(tmp, out / "summary.txt");
  return s;
}

} // namespace

int seed(const SeedOptions& opt) {
  const fs::path out = opt.out.empty() ? fs::path("runs") / opt.scene.stem() : opt.out;
  try {
    auto sc = scene::load_scene(opt.scene, opt.overrides);
    const auto summary = sc.config.dim == 2 ? seed_dim<2>(sc, out) : seed_dim<3>(sc, out);
    fmt::print("{}frame 0 in {}\n", summary, (out / "particles.h5").string());
    return Ok;
  } catch (const scene::SceneError& e) {
    fmt::print(stderr, "isph: {}\n", e.what());
    return InputError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "isph: {}\n", e.what());
    return RuntimeFailure;
  }
}

} // namespace app
