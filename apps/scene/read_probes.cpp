#include "reader.hpp"
#include <fmt/ranges.h>

namespace scene {

namespace {

/// A probe's `body:` as an index into the scene's bodies: the index itself, or a body's name.
int body_index(const Reader& r, const YAML::Node& probe, const std::string& path,
               const std::vector<Body>& bodies) {
  const auto n = probe["body"];
  const auto key = path + ".body";
  if (!n) r.fail(probe, key, "missing (a scene body's index or name)");
  if (n.IsScalar()) {
    const auto& text = n.Scalar();
    if (const int k = find_body(bodies, text); k >= 0) return k;
    if (!text.empty() && text.find_first_not_of("0123456789") == std::string::npos)
      return r.integer(n, key);
  }
  std::vector<std::string> names;
  for (const auto& b : bodies)
    if (!b.name.empty()) names.push_back(b.name);
  r.fail(
      n, key,
      fmt::format("neither a body's index (from 0) nor a body's name (named: {})",
                  names.empty() ? std::string("none") : fmt::format("{}", fmt::join(names, ", "))));
}

} // namespace

void read_probes(const Reader& r, const YAML::Node& t, const isph::SimulationConfig& c,
                 const std::vector<Body>& bodies, isph::ProbeSettings& out) {
  const auto each = [&](const char* kind, std::initializer_list<const char*> allowed,
                        const auto& read_one) {
    const auto list = t[kind];
    if (!list) return;
    const std::string path = fmt::format("probes.{}", kind);
    if (!list.IsSequence()) r.fail(list, path, "expected a list of probes");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string key = fmt::format("{}.{}", path, k);
      r.keys(list[k], key, allowed);
      const bool at = std::string(kind) == "pressure" || std::string(kind) == "velocity" ||
                      std::string(kind) == "gauges";
      if (at && !list[k]["at"]) r.fail(list[k], key + ".at", "missing");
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
  each("runup", {"name", "region"},
       [&](const YAML::Node& n, const std::string& key, const std::string& name) {
         const auto g = n["region"];
         if (!g) r.fail(n, key + ".region", "missing: the box {lo, hi} over the slope or wall");
         const auto box = r.box(g, key + ".region", c.dim);
         out.runup.push_back({name, box.lo, box.hi});
       });
  each("bodies", {"name", "body"},
       [&](const YAML::Node& n, const std::string& key, const std::string& name) {
         isph::BodyProbe b{name};
         b.body = body_index(r, n, key, bodies);
         out.bodies.push_back(b);
       });
  each("loads", {"name", "body", "region", "about"},
       [&](const YAML::Node& n, const std::string& key, const std::string& name) {
         isph::LoadProbe l{name};
         l.body = body_index(r, n, key, bodies);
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

} // namespace scene
