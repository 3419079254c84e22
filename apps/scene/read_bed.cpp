#include "geom/extruded_profile.hpp"
#include "isph/core/seeding.hpp"
#include "reader.hpp"

namespace scene {

namespace {

/// The first container among the bodies read so far, if any.
const Body* first_container(const Scene& s) {
  for (const auto& b : s.bodies)
    if (b.kind == Body::Kind::Container) return &b;
  return nullptr;
}

/// A slope as a number (rise over run) or as engineers write it, "1:N".
double read_slope(const Reader& r, const YAML::Node& n, const std::string& key) {
  double slope = 0.0;
  if (n.IsScalar() && n.Scalar().find(':') != std::string::npos) {
    const auto text = n.Scalar();
    const auto colon = text.find(':');
    try {
      const double rise = std::stod(text.substr(0, colon));
      const double run = std::stod(text.substr(colon + 1));
      slope = rise / run;
    } catch (const std::exception&) {
      r.fail(n, key, fmt::format("'{}' is not a slope (a number, or rise:run as in 1:20)", text));
    }
  } else {
    slope = r.number(n, key);
  }
  if (!(slope > 0.0) || !std::isfinite(slope))
    r.fail(n, key, "must be a positive rise over run (0.05, or 1:20); the beach rises along +x");
  return slope;
}

/// The points of `bed:`, [x, elevation] each, x increasing.
std::vector<geom::ProfilePoint> read_points(const Reader& r, const YAML::Node& n,
                                            const std::string& key) {
  if (!n.IsSequence() || n.size() < 2)
    r.fail(n, key, "expected a list of two or more points [x, elevation]");
  std::vector<geom::ProfilePoint> points;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const auto p = r.vec(n[i], fmt::format("{}.{}", key, i), 2);
    if (i > 0 && !(p[0] > points.back()[0]))
      r.fail(n[i], fmt::format("{}.{}", key, i), "x must increase from point to point");
    points.push_back({p[0], p[1]});
  }
  return points;
}

/// The beach's profile: from (start, level) up at `slope` to x = end, flat where it would rise
/// above `top`.
std::vector<geom::ProfilePoint> beach_profile(double start, double level, double slope, double end,
                                              double top) {
  std::vector<geom::ProfilePoint> points{{start, level}};
  const double crest = start + (top - level) / slope; // where the slope reaches the top
  if (crest < end) {
    points.push_back({crest, top});
    points.push_back({end, top});
  } else {
    points.push_back({end, level + slope * (end - start)});
  }
  return points;
}

} // namespace

void read_bed(const Reader& r, const YAML::Node& b, const std::string& path, const Scene& s,
              Body& body) {
  const auto& c = s.config;
  const int up = c.vertical_axis();
  const bool beach = static_cast<bool>(b["beach"]);
  const std::string key = path + (beach ? ".beach" : ".bed");
  const auto& n = beach ? b["beach"] : b["bed"];
  if (up == 0)
    r.fail(n, key,
           "a bed profile runs along x and rises against gravity: gravity along x has "
           "no such bed");
  if (body.kind != Body::Kind::Wall && body.kind != Body::Kind::Soil)
    r.fail(n, key, "a bed profile makes a wall or a soil body");
  const Body* container = first_container(s);
  // Where the bed's floor, far end, top and sides are when the scene does not say.
  const auto edge = [&](int axis, bool high) -> std::optional<double> {
    if (container) return high ? container->box.hi[axis] : container->box.lo[axis];
    if (s.domain_given) return high ? c.domain_hi[axis] : c.domain_lo[axis];
    return std::nullopt;
  };
  const auto needed = [&](const YAML::Node& m, const char* k, int axis, bool high, double& out) {
    if (m && m[k]) {
      out = r.number(m[k], Reader::join(key, k));
    } else if (const auto e = edge(axis, high)) {
      out = *e;
    } else {
      r.fail(n, Reader::join(key, k),
             "missing: without a container or a domain before this body, give it");
    }
  };
  std::vector<geom::ProfilePoint> points;
  YAML::Node options; // the map of keys besides the points (beach: all of them)
  if (beach) {
    r.keys(n, key, {"start", "slope", "level", "end", "across"});
    if (!n["start"]) r.fail(n, key + ".start", "missing: the x where the beach begins to rise");
    if (!n["slope"]) r.fail(n, key + ".slope", "missing: rise over run (0.05, or 1:20)");
    const double start = r.number(n["start"], key + ".start");
    const double slope = read_slope(r, n["slope"], key + ".slope");
    double level = 0.0, end = 0.0, top = std::numeric_limits<double>::infinity();
    needed(n, "level", up, false, level);
    needed(n, "end", 0, true, end);
    // Into the container's end wall, so that the beach's own end face is the container's.
    if (!n["end"] && container) end += isph::wall_layers(c) * c.dx;
    if (!(end > start))
      r.fail(n["end"] ? n["end"] : n["start"], key + ".end",
             fmt::format("the beach ends (x = {:g}) before it starts ({:g})", end, start));
    if (const auto e = edge(up, true)) top = *e;
    if (!(top > level)) r.fail(n, key + ".level", "the beach's foot lies above the top");
    points = beach_profile(start, level, slope, end, top);
    options = n;
  } else if (n.IsMap()) {
    r.keys(n, key, {"points", "across"});
    if (!n["points"]) r.fail(n, key + ".points", "missing: two or more points [x, elevation]");
    points = read_points(r, n["points"], key + ".points");
    options = n;
  } else {
    points = read_points(r, n, key);
  }
  double lowest = points.front()[1];
  for (const auto& p : points)
    lowest = std::min(lowest, p[1]);
  // A wall seeds only the layers under its surface: its base lies as deep as they reach (a
  // container's floor as thick). Soil fills the bed down to the floor.
  double base = lowest - isph::wall_layers(c) * c.dx;
  if (body.kind == Body::Kind::Soil) {
    const auto floor = edge(up, false);
    if (!floor)
      r.fail(n, key,
             "soil under a profile fills it down to the floor: put a container "
             "or a domain before this body");
    base = *floor;
    if (!(lowest > base))
      r.fail(n, key,
             fmt::format("the bed dips to {:g}, not above the floor at {:g}", lowest, base));
  }
  double lo = -1.0, hi = 1.0; // 2D: across is z, and the section is z = 0
  const int across = 3 - up;  // x along, the remaining axis across (3D)
  if (c.dim == 3) {
    if (options && options["across"]) {
      const auto a = r.vec(options["across"], key + ".across", 2);
      lo = a[0], hi = a[1];
      if (!(hi > lo)) r.fail(options["across"], key + ".across", "needs lo < hi");
    } else if (const auto l = edge(across, false)) {
      // Under the container's side walls too, where the container keeps the lattice's nodes.
      const double margin = isph::wall_layers(c) * c.dx;
      lo = *l - margin, hi = *edge(across, true) + margin;
    } else {
      r.fail(n, key + ".across",
             "missing: without a container or a domain before this body, "
             "give the extent [lo, hi] across the flume");
    }
  }
  double extent = std::max(points.back()[0] - points.front()[0], hi - lo);
  for (const auto& p : points)
    extent = std::max(extent, std::abs(p[1] - base));
  if (extent > 1e5 * c.dx)
    r.fail(n, key,
           fmt::format("the profile spans {:.4g} m, over 1e5 particle spacings (dx = {} m): a "
                       "unit mistake?",
                       extent, c.dx));
  try {
    body.mesh = geom::extruded_profile(points, base, 0, up, lo, hi);
  } catch (const geom::MeshError& e) {
    r.fail(n, key, e.what());
  }
}

} // namespace scene
