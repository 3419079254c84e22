#include "isph/io/output.hpp"
#include "reader.hpp"

namespace scene {

Body read_body(const Reader& r, const YAML::Node& b, std::size_t k,
               const std::filesystem::path& base, Scene& s) {
  auto& c = s.config;
  const auto path = fmt::format("bodies.{}", k);
  r.keys(b, path,
         {"name", "kind", "box", "inner", "mesh", "bed", "beach", "velocity", "open_top", "motion",
          "prescribed"});
  Body body;
  body.name = b["name"] ? b["name"].as<std::string>() : fmt::format("body{}", k);
  // Probes and metrics.csv name a body by its name, which heads CSV columns.
  if (!isph::is_column_name(body.name))
    r.fail(b["name"], path + ".name",
           fmt::format("'{}' is empty or has a comma, quote or space; use letters, digits, _",
                       body.name));
  if (const int j = find_body(s.bodies, body.name); j >= 0)
    r.fail(
        b["name"] ? b["name"] : b, path + ".name",
        fmt::format(
            "'{}' is bodies.{}'s name too: give each body a name of its own{}", body.name, j,
            b["name"] ? "" : " (this one has none, so it takes 'body" + std::to_string(k) + "')"));
  if (!b["kind"]) r.fail(b, path + ".kind", "missing (water, soil, wall, container or structure)");
  body.kind = r.choice<Body::Kind>(b["kind"], path + ".kind");
  const char* kind = isph::word_of(body.kind);
  if (b["motion"]) {
    const auto motion = r.word(b["motion"], path + ".motion", {"fixed", "free", "prescribed"});
    const bool boundary = body.kind == Body::Kind::Structure || body.kind == Body::Kind::Wall ||
                          body.kind == Body::Kind::Container;
    if (!boundary || (motion == "free" && body.kind != Body::Kind::Structure))
      r.fail(b["motion"], path + ".motion",
             "a structure is fixed, free or prescribed; a wall or a container fixed or "
             "prescribed; water and soil move by themselves");
    if (motion == "free") c.free_bodies.push_back(static_cast<int>(k));
    if (motion == "prescribed") {
      if (!b["prescribed"])
        r.fail(b, path + ".prescribed",
               "missing: 'motion: prescribed' needs its 'prescribed:' "
               "block (x, y, z, angle, ...)");
      c.prescribed.push_back(read_prescribed(r, b["prescribed"], path + ".prescribed",
                                             static_cast<int>(k), base, c, s.warnings));
    }
  }
  if (b["prescribed"] && (c.prescribed.empty() || c.prescribed.back().body != static_cast<int>(k)))
    r.fail(b["prescribed"], path + ".prescribed", "given without 'motion: prescribed'");
  const char* box_key = body.kind == Body::Kind::Container ? "inner" : "box";
  if (b["mesh"] && body.kind == Body::Kind::Container)
    r.fail(b["mesh"], path + ".mesh", "a container is a box ('inner'); give a mesh as a wall");
  int shapes = 0;
  for (const char* shape : {box_key, "mesh", "bed", "beach"})
    shapes += static_cast<bool>(b[shape]);
  if (shapes > 1)
    r.fail(b, path, fmt::format("give one of '{}', 'mesh', 'bed' or 'beach'", box_key));
  if (b["bed"] || b["beach"]) {
    read_bed(r, b, path, s, body);
  } else if (b["mesh"]) {
    double domain_extent = 0.0; // the domain's largest side, when the scene gives one
    for (int a = 0; a < c.dim && s.domain_given; ++a)
      domain_extent = std::max(domain_extent, c.domain_hi[a] - c.domain_lo[a]);
    read_mesh(r, b["mesh"], path, base, c.dim, c.dx, domain_extent, body, s.warnings);
  } else {
    if (!b[box_key])
      r.fail(b, path + "." + box_key,
             fmt::format("missing: a {} needs '{}'{}", kind, box_key,
                         body.kind == Body::Kind::Container ? "" : ", 'mesh', 'bed' or 'beach'"));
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
    body.open_top = r.flag(b["open_top"], path + ".open_top");
  }
  return body;
}

} // namespace scene
