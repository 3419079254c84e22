#include "scene.hpp"
#include "geom/mesh_check.hpp"
#include "geom/mesh_seed.hpp"
#include "geom/wall_coverage.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <yaml-cpp/yaml.h>

namespace scene {

namespace {

/// Walks a YAML document, checking keys and types and naming file, line and key on any fault.
class Reader {
public:
  Reader(std::string file, std::set<std::string> overridden)
      : file_(std::move(file)), overridden_(std::move(overridden)) {}

  [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                         const std::string& why) const {
    std::string where = file_;
    if (overridden_.count(key))
      where = fmt::format("--set {}", key);
    else if (n.IsDefined() && n.Mark().line >= 0)
      where = fmt::format("{}:{}:{}", file_, n.Mark().line + 1, n.Mark().column + 1);
    throw SceneError(fmt::format("{}: key '{}': {}", where, key, why));
  }

  /// Fails on any key of map `n` (at path `path`) not in `allowed`.
  void keys(const YAML::Node& n, const std::string& path,
            std::initializer_list<const char*> allowed) const {
    if (!n.IsMap()) fail(n, path, "expected a mapping of keys to values");
    std::set<std::string> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) fail(kv.first, path, "a key must be a plain name");
      const auto k = kv.first.as<std::string>();
      // yaml-cpp keeps the first of two equal keys: the second would be ignored without a word.
      if (!seen.insert(k).second) fail(kv.first, join(path, k), "given twice");
      if (std::none_of(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; })) {
        std::string list;
        for (const char* a : allowed)
          list += fmt::format("{}{}", list.empty() ? "" : ", ", a);
        fail(kv.first, join(path, k), fmt::format("unknown key (allowed here: {})", list));
      }
    }
  }

  static std::string join(const std::string& path, const std::string& k) {
    return path.empty() ? k : path + "." + k;
  }

  double number(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a number");
    try {
      const double v = n.as<double>();
      if (!std::isfinite(v)) fail(n, key, "expected a finite number");
      return v;
    } catch (const YAML::Exception&) {
      fail(n, key, fmt::format("expected a number, got '{}'", n.Scalar()));
    }
  }

  void number(const YAML::Node& map, const std::string& path, const char* k, double& out) const {
    if (const auto n = map[k]) out = number(n, join(path, k));
  }

  void integer(const YAML::Node& map, const std::string& path, const char* k, int& out) const {
    if (const auto n = map[k]) {
      const double v = number(n, join(path, k));
      if (v != std::floor(v) || std::abs(v) > 1e9) fail(n, join(path, k), "expected an integer");
      out = static_cast<int>(v);
    }
  }

  void boolean(const YAML::Node& map, const std::string& path, const char* k, bool& out) const {
    if (const auto n = map[k]) {
      try {
        out = n.as<bool>();
      } catch (const YAML::Exception&) {
        fail(n, join(path, k), "expected true or false");
      }
    }
  }

  std::string word(const YAML::Node& n, const std::string& key,
                   const std::vector<std::string>& choices) const {
    if (!n.IsScalar()) fail(n, key, "expected a word");
    const auto s = n.Scalar();
    std::string list;
    for (const auto& c : choices) {
      if (s == c) return s;
      list += fmt::format("{}{}", list.empty() ? "" : ", ", c);
    }
    fail(n, key, fmt::format("'{}' is not one of: {}", s, list));
  }

  /// The value of enum E that the word at n names (the table isph::Words<E>); an error listing
  /// the words otherwise.
  template <class E>
  E choice(const YAML::Node& n, const std::string& key) const {
    return *isph::from_word<E>(word(n, key, isph::words_of<E>()));
  }

  /// The particle spacing `dx` of the scene `root` (given, positive).
  double dx(const YAML::Node& root) const {
    if (!root["dx"]) fail(root, "dx", "missing (the particle spacing in metres)");
    double value = 0.0;
    number(root, "", "dx", value);
    if (!(value > 0)) fail(root["dx"], "dx", "must be positive");
    return value;
  }

  /// A vector of exactly `dim` numbers.
  std::array<double, 3> vec(const YAML::Node& n, const std::string& key, int dim) const {
    if (!n.IsSequence() || static_cast<int>(n.size()) != dim)
      fail(n, key, fmt::format("expected a list of {} numbers", dim));
    std::array<double, 3> v{0, 0, 0};
    for (int a = 0; a < dim; ++a)
      v[a] = number(n[a], fmt::format("{}.{}", key, a));
    return v;
  }

  geom::Box box(const YAML::Node& n, const std::string& key, int dim) const {
    keys(n, key, {"lo", "hi"});
    if (!n["lo"] || !n["hi"]) fail(n, key, "a box needs both lo and hi");
    geom::Box b{vec(n["lo"], key + ".lo", dim), vec(n["hi"], key + ".hi", dim)};
    for (int a = 0; a < dim; ++a)
      if (!(b.hi[a] > b.lo[a]))
        fail(n["hi"], key + ".hi", fmt::format("hi must exceed lo along axis {}", a));
    return b;
  }

private:
  std::string file_;
  std::set<std::string> overridden_;
};

/// Applies one "a.b.c=value" override to the document.
std::string apply_override(YAML::Node root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError(fmt::format("--set '{}': expected key.path=value", assignment));
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw SceneError(fmt::format("--set {}: the value is not valid YAML ({})", path, e.msg));
  }
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');)
    parts.push_back(p);
  // yaml-cpp nodes are handles: descend by reassigning a handle from a fresh lookup each time.
  std::vector<YAML::Node> chain{root};
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    YAML::Node cur = chain.back();
    const auto& p = parts[k];
    if (cur.IsSequence()) {
      const auto idx = std::stoul(p);
      if (idx >= cur.size())
        throw SceneError(fmt::format("--set {}: no item {} in '{}'", path, p, p));
      chain.push_back(cur[idx]);
    } else {
      if (!cur[p]) cur[p] = YAML::Node(YAML::NodeType::Map);
      chain.push_back(cur[p]);
    }
  }
  YAML::Node last = chain.back();
  if (last.IsSequence()) {
    const auto idx = std::stoul(parts.back());
    if (idx >= last.size()) throw SceneError(fmt::format("--set {}: no such list item", path));
    last[idx] = value;
  } else {
    last[parts.back()] = value;
  }
  return path;
}

/// The node of dotted key `key` ("materials.soil.viscosity_max", "bodies.1.velocity") in `root`,
/// or of the longest prefix of it that the scene gives (a default value has no node of its own).
YAML::Node nearest_node(const YAML::Node& root, const std::string& key) {
  // Read through const nodes and move with reset(): a lookup or an assignment would change the
  // scene (yaml-cpp's operator= writes into the tree).
  YAML::Node at;
  at.reset(root);
  std::size_t from = 0;
  while (from <= key.size()) {
    const std::size_t dot = std::min(key.find('.', from), key.size());
    const std::string part = key.substr(from, dot - from);
    const YAML::Node here = at;
    const bool index = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
    const YAML::Node next = here.IsMap() ? here[part]
                            : here.IsSequence() && index && std::stoul(part) < here.size()
                                ? here[std::stoul(part)]
                                : YAML::Node(YAML::NodeType::Undefined);
    if (!next.IsDefined()) break;
    at.reset(next);
    from = dot + 1;
  }
  return at;
}

/// Loads, places and checks the mesh of body `path` (mesh: {file, unit, scale, rotate, translate,
/// section}); file paths are relative to `base`, the scene file's directory. A placed size far
/// from the particle spacing or far beyond the domain (when given) is taken for a unit mistake.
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

/// The `probes:` block (isph::ProbeSettings); its values are checked by isph::validate.
void read_probes(const Reader& r, const YAML::Node& t, const isph::SimulationConfig& c,
                 isph::ProbeSettings& out) {
  r.keys(t, "probes", {"interval", "pressure", "velocity", "gauges", "loads"});
  r.number(t, "probes", "interval", out.interval);
  const auto each = [&](const char* kind, std::initializer_list<const char*> allowed,
                        const auto& read_one) {
    const auto list = t[kind];
    if (!list) return;
    const std::string path = fmt::format("probes.{}", kind);
    if (!list.IsSequence()) r.fail(list, path, "expected a list of probes");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string key = fmt::format("{}.{}", path, k);
      r.keys(list[k], key, allowed);
      if (!list[k]["at"] && std::string(kind) != "loads") r.fail(list[k], key + ".at", "missing");
      const auto name = list[k]["name"];
      if (name && !name.IsScalar()) r.fail(name, key + ".name", "expected a name");
      read_one(list[k], key, name ? name.Scalar() : std::string());
    }
  };
  each("pressure", {"name", "at", "size", "normal"},
       [&](const YAML::Node& n, const std::string& key, const std::string& name) {
         isph::PressureProbe p{name, r.vec(n["at"], key + ".at", c.dim)};
         r.number(n, key, "size", p.size);
         if (n["normal"]) p.normal = r.vec(n["normal"], key + ".normal", c.dim);
         out.pressure.push_back(p);
       });
  each("velocity", {"name", "at"},
       [&](const YAML::Node& n, const std::string& key, const std::string& name) {
         out.velocity.push_back({name, r.vec(n["at"], key + ".at", c.dim)});
       });
  each("gauges", {"name", "at"},
       [&](const YAML::Node& n, const std::string& key, const std::string& name) {
         // The horizontal coordinates only: x in 2D, x and the other horizontal axis in 3D.
         const auto h = r.vec(n["at"], key + ".at", c.dim - 1);
         isph::WaveGauge g{name, {}};
         for (int a = 0, k = 0; a < c.dim; ++a)
           if (a != c.vertical_axis()) g.at[a] = h[k++];
         out.gauges.push_back(g);
       });
  each("loads", {"name", "body", "region", "about"},
       [&](const YAML::Node& n, const std::string& key, const std::string& name) {
         isph::LoadProbe l{name};
         if (!n["body"]) r.fail(n, key + ".body", "missing (the index of a scene body)");
         r.integer(n, key, "body", l.body);
         if (const auto g = n["region"]) {
           r.keys(g, key + ".region", {"lo", "hi"});
           if (!g["lo"] || !g["hi"]) r.fail(g, key + ".region", "a region needs both lo and hi");
           l.region = true;
           l.lo = r.vec(g["lo"], key + ".region.lo", c.dim);
           l.hi = r.vec(g["hi"], key + ".region.hi", c.dim);
         }
         if (n["about"]) l.about = r.vec(n["about"], key + ".about", c.dim);
         out.loads.push_back(l);
       });
}

Scene read(const YAML::Node& root, const std::string& name, const std::set<std::string>& overridden,
           const std::filesystem::path& base) {
  const Reader r(name, overridden);
  Scene s;
  s.file = name;
  auto& c = s.config;
  if (!root.IsMap()) r.fail(root, "(top)", "a scene is a mapping of keys to values");
  r.keys(root, "", {"dimension",  "dx",       "h_over_dx",  "kernel",   "gravity",    "domain",
                    "materials",  "bodies",   "time",       "pressure", "turbulence", "viscosity",
                    "suspension", "shifting", "coupling",   "contact",  "neighbours", "render",
                    "profiles",   "metrics",  "checkpoint", "probes"});
  if (!root["dimension"]) r.fail(root, "dimension", "missing (2 or 3)");
  r.integer(root, "", "dimension", c.dim);
  if (c.dim != 2 && c.dim != 3) r.fail(root["dimension"], "dimension", "must be 2 or 3");
  c.dx = r.dx(root);
  r.number(root, "", "h_over_dx", c.h_over_dx);
  if (const auto k = root["kernel"]) c.kernel = r.choice<isph::KernelType>(k, "kernel");
  if (const auto g = root["gravity"])
    c.gravity = r.vec(g, "gravity", c.dim);
  else
    c.gravity =
        c.dim == 2 ? std::array<double, 3>{0, -9.81, 0} : std::array<double, 3>{0, 0, -9.81};

  if (const auto d = root["domain"]) {
    r.keys(d, "domain", {"lo", "hi", "periodic"});
    if (d["lo"] || d["hi"]) {
      if (!d["lo"] || !d["hi"]) r.fail(d, "domain", "needs both lo and hi");
      c.domain_lo = r.vec(d["lo"], "domain.lo", c.dim);
      c.domain_hi = r.vec(d["hi"], "domain.hi", c.dim);
      for (int a = 0; a < c.dim; ++a)
        if (!(c.domain_hi[a] > c.domain_lo[a]))
          r.fail(d["hi"], "domain.hi", fmt::format("hi must exceed lo along axis {}", a));
      s.domain_given = true;
    }
    if (const auto p = d["periodic"]) {
      if (!p.IsSequence() || static_cast<int>(p.size()) != c.dim)
        r.fail(p, "domain.periodic", fmt::format("expected a list of {} booleans", c.dim));
      for (int a = 0; a < c.dim; ++a) {
        try {
          c.periodic[a] = p[a].as<bool>();
        } catch (const YAML::Exception&) {
          r.fail(p[a], "domain.periodic", "expected true or false");
        }
      }
      if (!s.domain_given &&
          std::any_of(c.periodic.begin(), c.periodic.end(), [](bool b) { return b; }))
        r.fail(d, "domain", "a periodic domain needs lo and hi");
    }
  }

  if (const auto m = root["materials"]) {
    r.keys(m, "materials", {"water", "soil", "structure"});
    if (const auto w = m["water"]) {
      r.keys(w, "materials.water", {"density", "viscosity"});
      r.number(w, "materials.water", "density", c.water.density);
      r.number(w, "materials.water", "viscosity", c.water.viscosity);
    }
    if (const auto w = m["soil"]) {
      const std::string p = "materials.soil";
      auto& so = c.soil;
      r.keys(w, p,
             {"model", "density", "viscosity", "viscosity_max", "cohesion", "friction_angle",
              "youngs_modulus", "poisson_ratio", "artificial_viscosity", "initial_stress"});
      if (w["model"]) so.model = r.choice<isph::SoilModel>(w["model"], p + ".model");
      r.number(w, p, "density", so.density);
      r.number(w, p, "viscosity", so.viscosity);
      r.number(w, p, "viscosity_max", so.viscosity_max);
      r.number(w, p, "cohesion", so.cohesion);
      r.number(w, p, "friction_angle", so.friction_angle);
      r.number(w, p, "youngs_modulus", so.elastic.youngs_modulus);
      r.number(w, p, "poisson_ratio", so.elastic.poisson_ratio);
      r.number(w, p, "artificial_viscosity", so.elastic.alpha);
      if (w["initial_stress"]) {
        so.elastic.initial_stress =
            r.choice<isph::InitialStress>(w["initial_stress"], p + ".initial_stress");
      }
    }
    if (const auto w = m["structure"]) {
      const std::string p = "materials.structure";
      r.keys(w, p, {"density"});
      r.number(w, p, "density", c.structure.density);
    }
  }

  if (const auto t = root["time"]) {
    const std::string p = "time";
    r.keys(t, p, {"end", "output_interval", "cfl", "viscous", "force", "dt_max", "dt_min"});
    r.number(t, p, "end", c.time.end);
    r.number(t, p, "output_interval", c.time.output_interval);
    r.number(t, p, "cfl", c.time.cfl);
    r.number(t, p, "viscous", c.time.viscous);
    r.number(t, p, "force", c.time.force);
    r.number(t, p, "dt_max", c.time.dt_max);
    r.number(t, p, "dt_min", c.time.dt_min);
  }
  if (const auto t = root["pressure"]) {
    const std::string p = "pressure";
    if (t["tolerance"])
      r.fail(t["tolerance"], "pressure.tolerance",
             "no longer a key: the PPE's iterative solvers stop at pressure.density_error, the "
             "density change a step the solve leaves (RMS, default 1e-7; docs/method.md); remove "
             "the key or set density_error instead");
    r.keys(t, p,
           {"solver", "preconditioner", "density_error", "max_iterations", "gamma",
            "surface_threshold", "gradient", "clamp_negative", "amg_max_solves",
            "amg_iteration_rise"});
    r.boolean(t, p, "clamp_negative", c.pressure.clamp_negative);
    if (t["gradient"])
      c.pressure.gradient = r.choice<isph::PressureGradient>(t["gradient"], "pressure.gradient");
    if (t["solver"])
      c.pressure.solver = r.choice<isph::LinearSolver>(t["solver"], "pressure.solver");
    if (t["preconditioner"])
      c.pressure.preconditioner =
          r.choice<isph::Preconditioner>(t["preconditioner"], "pressure.preconditioner");
    r.number(t, p, "density_error", c.pressure.density_error);
    r.integer(t, p, "max_iterations", c.pressure.max_iterations);
    r.number(t, p, "gamma", c.pressure.gamma);
    r.number(t, p, "surface_threshold", c.pressure.surface_threshold);
    r.integer(t, p, "amg_max_solves", c.pressure.amg_reuse.max_solves);
    r.number(t, p, "amg_iteration_rise", c.pressure.amg_reuse.iteration_rise);
  }
  if (const auto t = root["turbulence"]) {
    const std::string p = "turbulence";
    r.keys(t, p, {"enabled", "cs", "length_over_h", "wall_function"});
    r.boolean(t, p, "wall_function", c.turbulence.wall_function);
    r.boolean(t, p, "enabled", c.turbulence.enabled);
    r.number(t, p, "cs", c.turbulence.cs);
    r.number(t, p, "length_over_h", c.turbulence.length_over_h);
  }
  if (const auto t = root["viscosity"]) {
    const std::string p = "viscosity";
    r.keys(t, p, {"solve", "tolerance", "max_iterations"});
    if (t["solve"]) c.viscosity.solve = r.choice<isph::ViscousSolve>(t["solve"], "viscosity.solve");
    r.number(t, p, "tolerance", c.viscosity.tolerance);
    r.integer(t, p, "max_iterations", c.viscosity.max_iterations);
  }
  if (const auto t = root["suspension"]) {
    const std::string p = "suspension";
    r.keys(t, p, {"enabled", "friction"});
    r.boolean(t, p, "enabled", c.suspension.enabled);
    r.number(t, p, "friction", c.suspension.friction);
  }
  if (const auto t = root["shifting"]) {
    const std::string p = "shifting";
    r.keys(t, p, {"enabled", "coefficient", "tensile", "max_over_dx"});
    r.boolean(t, p, "enabled", c.shifting.enabled);
    r.number(t, p, "coefficient", c.shifting.coefficient);
    r.number(t, p, "tensile", c.shifting.tensile);
    r.number(t, p, "max_over_dx", c.shifting.max_over_dx);
  }
  if (const auto t = root["coupling"]) {
    const std::string p = "coupling";
    r.keys(t, p, {"tolerance", "max_iterations", "relaxation", "history", "cfl"});
    r.number(t, p, "tolerance", c.coupling.tolerance);
    r.integer(t, p, "max_iterations", c.coupling.max_iterations);
    r.number(t, p, "relaxation", c.coupling.relaxation);
    r.integer(t, p, "history", c.coupling.history);
    r.number(t, p, "cfl", c.coupling.cfl);
  }
  if (const auto t = root["contact"]) {
    const std::string p = "contact";
    r.keys(t, p, {"friction", "period_steps", "damping"});
    r.number(t, p, "friction", c.contact.friction);
    r.number(t, p, "period_steps", c.contact.period_steps);
    r.number(t, p, "damping", c.contact.damping);
  }
  if (const auto t = root["render"]) {
    const std::string p = "render";
    auto& R = s.render;
    r.keys(t, p,
           {"enabled", "color", "width", "height", "range", "dir", "camera", "surfaces", "walls"});
    R.enabled = true;
    r.boolean(t, p, "enabled", R.enabled);
    r.boolean(t, p, "surfaces", R.surfaces);
    if (t["walls"]) {
      bool walls = true;
      r.boolean(t, p, "walls", walls);
      R.walls = walls ? 1 : 0;
    }
    if (t["color"])
      R.color = r.word(t["color"], "render.color",
                       {"phase", "velocity", "pressure", "concentration", "stress"});
    if (R.color == "concentration") R.range = {0.0, 1.0};
    r.integer(t, p, "width", R.width);
    r.integer(t, p, "height", R.height);
    if (R.width < 64 || R.width > 8192) r.fail(t["width"], "render.width", "must lie in 64..8192");
    if (R.height < 64 || R.height > 8192)
      r.fail(t["height"], "render.height", "must lie in 64..8192");
    if (t["range"]) {
      const auto v = r.vec(t["range"], "render.range", 2);
      R.range = {v[0], v[1]};
      if (!(v[1] > v[0])) r.fail(t["range"], "render.range", "needs [low, high] with high > low");
    } else if (R.color != "phase" && R.color != "concentration" && R.enabled) {
      r.fail(t, "render.range",
             "needed with velocity, pressure or stress colouring (the colour bar "
             "of a running simulation cannot be fitted in advance)");
    }
    if (const auto cam = t["camera"]) {
      const std::string q = "render.camera";
      r.keys(cam, q, {"lo", "hi", "azimuth", "elevation", "zoom"});
      if (cam["lo"] || cam["hi"]) {
        const int dims = cam["lo"] && cam["lo"].IsSequence() && cam["lo"].size() == 3 ? 3 : 2;
        if (!cam["lo"] || !cam["hi"]) r.fail(cam, q, "a region needs both lo and hi");
        const auto lo = r.vec(cam["lo"], q + ".lo", dims);
        const auto hi = r.vec(cam["hi"], q + ".hi", dims);
        for (int a = 0; a < dims; ++a) {
          if (!(hi[a] > lo[a])) r.fail(cam, q, "needs hi > lo on every axis");
          R.lo[a] = lo[a];
          R.hi[a] = hi[a];
        }
        R.region_given = true;
      }
      r.number(cam, q, "azimuth", R.azimuth);
      r.number(cam, q, "elevation", R.elevation);
      r.number(cam, q, "zoom", R.zoom);
      if (!(R.zoom > 0)) r.fail(cam["zoom"], q + ".zoom", "must be positive");
    }
    if (t["dir"]) {
      if (!t["dir"].IsScalar()) r.fail(t["dir"], "render.dir", "expected a directory path");
      R.dir = t["dir"].Scalar();
    }
  }
  if (const auto t = root["profiles"]) {
    const std::string p = "profiles";
    auto& B = s.profiles;
    r.keys(t, p, {"enabled", "times", "bin"});
    B.enabled = true;
    r.boolean(t, p, "enabled", B.enabled);
    r.number(t, p, "bin", B.bin);
    if (!(B.bin >= 0)) r.fail(t["bin"], "profiles.bin", "must not be negative (0: dx)");
    if (const auto ts = t["times"]) {
      if (!ts.IsSequence()) r.fail(ts, "profiles.times", "expected a list of times [s]");
      for (std::size_t k = 0; k < ts.size(); ++k) {
        const auto key = fmt::format("profiles.times.{}", k);
        const double v = r.number(ts[k], key);
        const double frames = v / c.time.output_interval;
        if (!(v > 0 && v <= c.time.end * (1 + 1e-12)) ||
            std::abs(frames - std::round(frames)) > 1e-6)
          r.fail(ts[k], key,
                 fmt::format("{} s is not an output time (a multiple of time.output_interval = "
                             "{} s, up to time.end = {} s)",
                             v, c.time.output_interval, c.time.end));
        B.times.push_back(v);
      }
    }
  }
  if (const auto t = root["probes"]) read_probes(r, t, c, s.probes);
  if (const auto t = root["checkpoint"]) {
    const std::string p = "checkpoint";
    auto& B = s.checkpoint;
    r.keys(t, p, {"every_steps", "every_minutes"});
    r.integer(t, p, "every_steps", B.every_steps);
    r.number(t, p, "every_minutes", B.every_minutes);
    if (B.every_steps < 0)
      r.fail(t["every_steps"], "checkpoint.every_steps", "must not be negative (0: off)");
    if (!(B.every_minutes >= 0))
      r.fail(t["every_minutes"], "checkpoint.every_minutes", "must not be negative (0: off)");
  }
  if (const auto t = root["metrics"]) {
    const std::string p = "metrics";
    r.keys(t, p, {"structure", "behind"});
    if (t["structure"]) s.metrics.structure = t["structure"].as<std::string>();
    if (t["behind"]) {
      const auto v = r.vec(t["behind"], p + ".behind", 2);
      if (!(v[1] > v[0]))
        r.fail(t["behind"], p + ".behind", "expected [x_lo, x_hi] with x_hi > x_lo [m]");
      s.metrics.behind = {v[0], v[1]};
      s.metrics.behind_given = true;
    }
  }
  if (const auto t = root["neighbours"]) {
    const std::string p = "neighbours";
    r.keys(t, p, {"reorder_every"});
    r.integer(t, p, "reorder_every", c.neighbours.reorder_every);
  }

  const auto bodies = root["bodies"];
  if (!bodies) r.fail(root, "bodies", "missing: a scene needs at least one body of water or soil");
  if (!bodies.IsSequence()) r.fail(bodies, "bodies", "expected a list of bodies");
  if (bodies.size() > 65535) r.fail(bodies, "bodies", "at most 65535 bodies");
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const auto b = bodies[k];
    const auto path = fmt::format("bodies.{}", k);
    r.keys(b, path, {"name", "kind", "box", "inner", "mesh", "velocity", "open_top", "motion"});
    Body body;
    body.name = b["name"] ? b["name"].as<std::string>() : fmt::format("body{}", k);
    if (!b["kind"])
      r.fail(b, path + ".kind", "missing (water, soil, wall, container or structure)");
    const auto kind =
        r.word(b["kind"], path + ".kind", {"water", "soil", "wall", "container", "structure"});
    using K = Body::Kind;
    for (const K each : {K::Water, K::Soil, K::Wall, K::Container, K::Structure})
      if (kind == kind_name(each)) body.kind = each;
    if (b["motion"]) {
      if (body.kind != Body::Kind::Structure)
        r.fail(b["motion"], path + ".motion", "only a structure moves (fixed or free)");
      if (r.word(b["motion"], path + ".motion", {"fixed", "free"}) == "free")
        c.free_bodies.push_back(static_cast<int>(k));
    }
    const char* box_key = body.kind == Body::Kind::Container ? "inner" : "box";
    if (b["mesh"] && body.kind == Body::Kind::Container)
      r.fail(b["mesh"], path + ".mesh", "a container is a box ('inner'); give a mesh as a wall");
    if (b["mesh"] && b[box_key])
      r.fail(b["mesh"], path + ".mesh", "give either 'box' or 'mesh', not both");
    if (b["mesh"]) {
      double domain_extent = 0.0; // the domain's largest side, when the scene gives one
      for (int a = 0; a < c.dim && s.domain_given; ++a)
        domain_extent = std::max(domain_extent, c.domain_hi[a] - c.domain_lo[a]);
      read_mesh(r, b["mesh"], path, base, c.dim, c.dx, domain_extent, body, s.warnings);
    } else {
      if (!b[box_key])
        r.fail(b, path + "." + box_key,
               fmt::format("missing: a {} needs '{}'{}", kind, box_key,
                           body.kind == Body::Kind::Container ? "" : " or 'mesh'"));
      body.box = r.box(b[box_key], path + "." + box_key, c.dim);
    }
    if (b["velocity"]) {
      const bool free = !c.free_bodies.empty() && c.free_bodies.back() == static_cast<int>(k);
      if (body.kind != Body::Kind::Water && !free)
        r.fail(b["velocity"], path + ".velocity",
               "only water bodies and structures with 'motion: free' start moving");
      body.velocity = r.vec(b["velocity"], path + ".velocity", c.dim);
    }
    if (b["open_top"]) {
      if (body.kind != Body::Kind::Container)
        r.fail(b["open_top"], path + ".open_top", "only containers have a top");
      r.boolean(b, path, "open_top", body.open_top);
    }
    s.bodies.push_back(body);
  }
  if (!s.metrics.structure.empty() &&
      std::none_of(s.bodies.begin(), s.bodies.end(), [&](const Body& b) {
        return b.kind == Body::Kind::Structure && b.name == s.metrics.structure;
      }))
    r.fail(root["metrics"]["structure"], "metrics.structure",
           fmt::format("no structure body is named '{}'", s.metrics.structure));
  if (std::none_of(s.bodies.begin(), s.bodies.end(), [](const Body& b) {
        return b.kind == Body::Kind::Water || b.kind == Body::Kind::Soil;
      }))
    r.fail(bodies, "bodies", "no body of kind water or soil: nothing would move");
  try {
    // Without a `domain` the seeding makes it the bodies' bounds with margins: check the bounds.
    isph::SimulationConfig bounded = c;
    if (!s.domain_given) {
      for (int a = 0; a < c.dim; ++a) {
        bounded.domain_lo[a] = 1e300, bounded.domain_hi[a] = -1e300;
        for (const auto& b : s.bodies) {
          const auto box = b.mesh ? geom::bounding_box(*b.mesh) : b.box;
          bounded.domain_lo[a] = std::min(bounded.domain_lo[a], box.lo[a]);
          bounded.domain_hi[a] = std::max(bounded.domain_hi[a], box.hi[a]);
        }
      }
    }
    isph::validate(bounded);
    isph::validate(s.probes, bounded, static_cast<int>(s.bodies.size()));
  } catch (const isph::ConfigError& e) {
    // The one validator's verdict, pointed at the key's line (or its nearest given parent's).
    if (e.key().empty()) throw SceneError(fmt::format("{}: {}", name, e.what()));
    r.fail(nearest_node(root, e.key()), e.key(), e.why());
  }
  YAML::Emitter out;
  out << root;
  s.resolved_yaml = std::string(out.c_str()) + "\n";
  return s;
}

} // namespace

const char* kind_name(Body::Kind k) {
  switch (k) {
  case Body::Kind::Water:
    return "water";
  case Body::Kind::Soil:
    return "soil";
  case Body::Kind::Wall:
    return "wall";
  case Body::Kind::Container:
    return "container";
  case Body::Kind::Structure:
    return "structure";
  }
  return "?";
}

Scene parse_scene(const std::string& text, const std::string& name,
                  const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SceneError(fmt::format("{}:{}:{}: not valid YAML: {}", name, e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  if (!root.IsDefined() || root.IsNull())
    throw SceneError(fmt::format("{}: the scene is empty", name));
  std::set<std::string> overridden;
  for (const auto& o : overrides)
    overridden.insert(apply_override(root, o));
  try {
    return read(root, name, overridden, std::filesystem::path(name).parent_path());
  } catch (const YAML::Exception& e) {
    // A value of a shape the reader did not check for (found by fuzzing: no such input may end
    // the process); the reader's own checks give the clearer messages.
    throw SceneError(fmt::format("{}:{}:{}: {}", name, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
}

std::optional<double> scene_dx(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
  if (!root.IsMap() || !root["dx"]) return std::nullopt;
  return Reader(file.string(), {}).dx(root);
}

Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  std::ifstream in(file);
  if (!in)
    throw SceneError(fmt::format("{}: cannot open the scene file (does it exist?)", file.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  auto s = parse_scene(ss.str(), file.string(), overrides);
  s.file = file;
  return s;
}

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
  // Enough wall layers to cover the kernel support next to the fluid.
  const double radius = (c.kernel == isph::KernelType::Quintic ? 3.0 : 2.0) * c.h();
  const int layers = static_cast<int>(std::ceil(radius / dx - 1e-9));
  geom::LatticeOccupancy taken(dx, D);
  isph::Particles<D> P;
  auto add = [&](const std::vector<geom::Point>& pts, isph::Phase ph,
                 const std::array<double, 3>& vel, double rho, std::size_t body) {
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
  // A container's open top is the side gravity points away from: the axis of gravity's largest
  // component (the last axis if there is none), at its high end if gravity points to its low end.
  geom::OpenSide top{D - 1, true};
  for (int a = 0; a < D; ++a)
    if (std::abs(c.gravity[a]) > std::abs(c.gravity[top.axis])) top.axis = a;
  top.high = c.gravity[top.axis] <= 0.0;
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
      // Walls and structures stand in for water in the kernel sums: they carry
      // the water's rest density; the structure's own density enters its mass properties.
      const bool elastic = c.soil.model == isph::SoilModel::Elastic;
      const auto phase = kind == K::Water ? isph::Phase::Water
                         : kind == K::Soil
                             ? (elastic ? isph::Phase::ElasticSoil : isph::Phase::Soil)
                         : kind == K::Wall ? isph::Phase::Wall
                                           : isph::Phase::Structure;
      add(nodes, phase, b.velocity, kind == K::Soil ? c.soil.density : c.water.density, k);
    }
  if (P.size() == 0)
    throw SceneError(
        fmt::format("{}: the bodies hold no particles at dx = {} m", s.file.string(), dx));
  warn_thin_walls(s, P, radius);

  if (!s.domain_given) {
    // Bounding box of the particles, with a kernel support of margin, and as much room again
    // above (against gravity) as the scene is tall, for splashes.
    for (int a = 0; a < D; ++a) {
      double lo = 1e300, hi = -1e300;
      for (const auto& x : P.x) {
        lo = std::min(lo, x[a]);
        hi = std::max(hi, x[a]);
      }
      c.domain_lo[a] = lo - radius;
      c.domain_hi[a] = hi + radius + (a == D - 1 ? hi - lo : 0.0);
    }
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
