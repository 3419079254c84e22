#include "reader.hpp"

namespace scene {

Body read_body(const Reader& r, const YAML::Node& b, std::size_t k,
               const std::filesystem::path& base, Scene& s) {
  auto& c = s.config;
  const auto path = fmt::format("bodies.{}", k);
  r.keys(b, path, {"name", "kind", "box", "inner", "mesh", "velocity", "open_top", "motion"});
  Body body;
  body.name = b["name"] ? b["name"].as<std::string>() : fmt::format("body{}", k);
  if (!b["kind"]) r.fail(b, path + ".kind", "missing (water, soil, wall, container or structure)");
  body.kind = r.choice<Body::Kind>(b["kind"], path + ".kind");
  const char* kind = isph::word_of(body.kind);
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
    body.open_top = r.flag(b["open_top"], path + ".open_top");
  }
  return body;
}

} // namespace scene
