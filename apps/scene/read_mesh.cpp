#include "geom/mesh_check.hpp"
#include "reader.hpp"

namespace scene {

void read_mesh(const Reader& r, const YAML::Node& m, const std::string& path,
               const std::filesystem::path& base, int dim, double dx, double domain_extent,
               Body& body, std::vector<std::string>& warnings) {
  const auto mp = path + ".mesh";
  r.keys(m, mp, {"file", "unit", "scale", "rotate", "translate", "section"});
  if (!m["file"] || !m["file"].IsScalar())
    r.fail(m, mp + ".file", "missing: the mesh file (STL, OBJ or PLY)");
  std::filesystem::path file = m["file"].Scalar();
  if (file.is_relative()) file = base / file;
  geom::Transform t;
  r.number(m, mp, "scale", t.scale);
  if (!(t.scale > 0)) r.fail(m["scale"], mp + ".scale", "must be positive");
  if (m["unit"]) {
    if (!m["unit"].IsScalar()) r.fail(m["unit"], mp + ".unit", "expected m, cm, mm, in or ft");
    try {
      t.scale *= geom::unit_scale(m["unit"].Scalar());
    } catch (const geom::MeshError& e) {
      r.fail(m["unit"], mp + ".unit", e.what());
    }
  }
  if (m["rotate"]) t.rotate_deg = r.vec(m["rotate"], mp + ".rotate", 3);
  if (m["translate"]) t.translate = r.vec(m["translate"], mp + ".translate", 3);
  r.number(m, mp, "section", body.section);
  try {
    auto mesh = geom::transformed(geom::load_mesh(file), t);
    const auto report = geom::check_mesh(mesh, file.string());
    if (!report.ok()) {
      std::string all;
      for (const auto& f : report.faults)
        all += (all.empty() ? "" : "; ") + f;
      r.fail(m["file"], mp + ".file", all);
    }
    for (const auto& w : report.warnings)
      warnings.push_back(w);
    double extent = 0.0;
    for (int a = 0; a < dim; ++a)
      extent = std::max(extent, report.bbox.hi[a] - report.bbox.lo[a]);
    if (extent > 1e5 * dx)
      r.fail(m["file"], mp + ".file",
             fmt::format("the placed mesh is {:.4g} m across, {:.3g} particle spacings: a unit "
                         "mistake? (set mesh.unit: mm if it was drawn in millimetres)",
                         extent, extent / dx));
    if (domain_extent > 0 && extent > 10 * domain_extent)
      r.fail(m["file"], mp + ".file",
             fmt::format("the placed mesh is {:.4g} m across, {:.3g} times the domain ({:.4g} m): "
                         "a unit mistake? (mesh.unit, mesh.scale)",
                         extent, extent / domain_extent, domain_extent));
    if (extent < 2 * dx)
      r.fail(m["file"], mp + ".file",
             fmt::format("the placed mesh is {:.4g} m across, under two particle spacings "
                         "(dx = {} m): a unit mistake? (mesh.unit, mesh.scale)",
                         extent, dx));
    if (dim == 2 && !(body.section > report.bbox.lo[2] && body.section < report.bbox.hi[2]))
      r.fail(
          m["section"] ? m["section"] : m["file"], mp + ".section",
          fmt::format("the plane z = {} misses the placed mesh (z from {:.4g} to {:.4g} m): a 2D "
                      "scene uses the mesh's section by that plane",
                      body.section, report.bbox.lo[2], report.bbox.hi[2]));
    body.mesh = std::move(mesh);
    body.mesh_file = file;
  } catch (const geom::MeshError& e) {
    r.fail(m["file"], mp + ".file", e.what());
  }
}

} // namespace scene
