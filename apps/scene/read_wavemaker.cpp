#include "isph/waves/wave_theory.hpp"
#include "reader.hpp"
#include <numbers>

namespace scene {

namespace {

/// The water's depth in front of a paddle: the top of the water bodies' boxes that start at or
/// just beyond its face, over the paddle's foot; 0 when none does.
double water_depth_at(const Scene& s, const geom::Box& paddle, int up) {
  double top = 0.0;
  const double face = paddle.hi[0], dx = s.config.dx;
  for (const auto& b : s.bodies) {
    if (b.kind != Body::Kind::Water || b.mesh) continue;
    if (b.box.lo[0] <= face + 2 * dx && b.box.hi[0] > face) top = std::max(top, b.box.hi[up]);
  }
  return std::max(0.0, top - paddle.lo[up]);
}

/// How far the water runs in front of the paddle's face (the farthest water body's end).
double water_ahead(const Scene& s, const geom::Box& paddle) {
  double end = paddle.hi[0];
  for (const auto& b : s.bodies)
    if (b.kind == Body::Kind::Water)
      end = std::max(end, b.mesh ? geom::bounding_box(*b.mesh).hi[0] : b.box.hi[0]);
  return end - paddle.hi[0];
}

/// How far the paddle can go back before it meets the container it stands in (infinity
/// without one).
double room_behind(const Scene& s, const geom::Box& paddle) {
  double room = std::numeric_limits<double>::infinity();
  for (const auto& b : s.bodies)
    if (b.kind == Body::Kind::Container && b.box.lo[0] <= paddle.lo[0] &&
        b.box.hi[0] >= paddle.hi[0])
      room = std::min(room, paddle.lo[0] - b.box.lo[0]);
  return room;
}

} // namespace

void read_wavemaker(const Reader& r, const YAML::Node& n, const std::filesystem::path& base,
                    Scene& s) {
  auto& c = s.config;
  const std::string path = "wavemaker";
  r.keys(n, path, {"paddle", "kind", "wave", "height", "period", "depth", "ramp", "order", "file"});
  if (!n["paddle"]) r.fail(n, path + ".paddle", "missing: the paddle's box at rest ({lo, hi})");
  Body paddle;
  paddle.name = "wavemaker";
  if (const int j = find_body(s.bodies, paddle.name); j >= 0)
    r.fail(n, path,
           fmt::format("bodies.{} is named 'wavemaker', the name of the paddle this block makes: "
                       "rename that body",
                       j));
  paddle.kind = Body::Kind::Wall;
  paddle.box = r.box(n["paddle"], path + ".paddle", c.dim);
  const std::string kind =
      n["kind"] ? r.word(n["kind"], path + ".kind", {"piston", "flap"}) : std::string("piston");
  if (!n["wave"]) r.fail(n, path + ".wave", "missing (regular, solitary or file)");
  const std::string wave = r.word(n["wave"], path + ".wave", {"regular", "solitary", "file"});
  const int up = c.vertical_axis();
  const double g = std::abs(c.gravity[up]);
  if (!(g > 0)) r.fail(n, path, "a wavemaker needs gravity, the waves' restoring force");
  const auto positive = [&](const char* key, const char* unit) {
    if (!n[key])
      r.fail(n, path + "." + key, fmt::format("missing: a {} wave needs it ({})", wave, unit));
    const double v = r.number(n[key], path + "." + key);
    if (!(v > 0)) r.fail(n[key], path + "." + key, fmt::format("must be > 0 ({})", unit));
    return v;
  };
  const auto unused = [&](std::initializer_list<const char*> keys) {
    for (const char* k : keys)
      if (n[k]) r.fail(n[k], path + "." + k, fmt::format("not a key of a {} wave", wave));
  };
  if (kind == "flap" && wave != "regular")
    r.fail(n["wave"], path + ".wave",
           "a flap makes regular waves; a solitary wave or a "
           "trajectory from a file needs a piston");
  isph::PrescribedMotion m;
  m.body = static_cast<int>(s.bodies.size());
  const double ahead = water_ahead(s, paddle.box), behind = room_behind(s, paddle.box);
  const double water = water_depth_at(s, paddle.box, up);
  double depth = water;
  if (wave != "file") {
    if (n["depth"]) depth = positive("depth", "m");
    if (!(depth > 0))
      r.fail(n, path + ".depth", "no water box in front of the paddle to take it from: give it");
    if (water > 0 && std::abs(depth - water) > c.dx)
      s.warnings.push_back(fmt::format("{}.depth = {:g} m, but the water in front of the paddle "
                                       "is {:g} m deep",
                                       path, depth, water));
  }
  std::string aim;
  double stroke = 0.0, back = 0.0, extra = 0.0; // extra: a second harmonic's travel, each way
  if (wave == "regular") {
    unused({"file"});
    const double H = positive("height", "m"), T = positive("period", "s");
    double ramp = 2.0 * T;
    if (n["ramp"]) {
      ramp = r.number(n["ramp"], path + ".ramp");
      if (ramp < 0) r.fail(n["ramp"], path + ".ramp", "must be >= 0 (s; 0: no ramp)");
    }
    int order = 1;
    r.integer(n, path, "order", order);
    if (order != 1 && order != 2)
      r.fail(n["order"], path + ".order",
             "must be 1 (Biesel's linear motion) or 2 (with Madsen's second harmonic)");
    if (order == 2 && kind != "piston")
      r.fail(n["order"], path + ".order",
             "second-order generation (Madsen 1971) is a piston's: use kind: piston or order: 1");
    const double k = isph::wavenumber(T, depth, g), kd = k * depth, L = 2 * std::numbers::pi / k;
    const double transfer = kind == "piston" ? isph::piston_transfer(kd) : isph::flap_transfer(kd);
    stroke = H / transfer;
    if (!std::isfinite(stroke) || !(stroke > 0))
      r.fail(n, path,
             fmt::format("linear theory gives no finite stroke for H = {:g} m, T = {:g} "
                         "s, d = {:g} m: check their values and units",
                         H, T, depth));
    back = 0.5 * stroke;
    std::string second;
    if (kind == "piston") {
      std::vector<isph::MotionSignal::SineTerm> harmonics{{0.5 * stroke, T, 0.0}};
      if (order == 2) {
        const double X2 = isph::madsen_second_harmonic(H, k, depth);
        harmonics.push_back({X2, 0.5 * T, 0.0});
        extra = std::abs(X2); // at most: the harmonics' peaks need not coincide
        second = fmt::format(", plus Madsen's second harmonic of {:.4g} m (Stokes' bound "
                             "harmonic {:.4g} m)",
                             X2, isph::stokes_second_harmonic(H, k, depth));
      }
      m.position[0] = isph::MotionSignal::sines(harmonics, ramp);
    } else {
      // Hinged at the paddle's foot on its water side; the stroke is the travel at the still
      // water level, depth above the hinge.
      m.pivot = {paddle.box.hi[0], 0.0, 0.0};
      m.pivot[up] = paddle.box.lo[up];
      m.axis = {0.0, c.dim == 3 ? 1.0 : 0.0, c.dim == 3 ? 0.0 : 1.0};
      if (c.dim == 3 && up != 2) r.fail(n, path + ".kind", "a 3D flap needs gravity along z");
      m.angle = isph::MotionSignal::sine(std::atan(0.5 * stroke / depth), T, 0.0, ramp);
      back = 0.5 * stroke * paddle.box.hi[up] / depth; // the paddle's top swings farther
    }
    aim = fmt::format("regular waves H = {:g} m, T = {:g} s over d = {:g} m: L = {:.4g} m, "
                      "c = {:.4g} m/s, kd = {:.3g}; a {} stroke of {:.4g} m (Biesel's H/S = "
                      "{:.4g}){}, ramped in over {:g} s",
                      H, T, depth, L, L / T, kd, kind, stroke, transfer, second, ramp);
    const double miche = isph::miche_height(k, depth);
    if (H > miche)
      s.warnings.push_back(fmt::format("{}: H = {:g} m is above Miche's limit {:.4g} m "
                                       "(0.142 L tanh kd): the waves will break",
                                       path, H, miche));
    if (H / depth > isph::kMcCowanRatio)
      s.warnings.push_back(fmt::format("{}: H / d = {:.3g} is above McCowan's 0.78: the waves "
                                       "will break",
                                       path, H / depth));
    const double ursell = isph::ursell_number(H, k, depth);
    if (ursell > 8 * std::numbers::pi * std::numbers::pi / 3)
      s.warnings.push_back(fmt::format(
          "{}: the Ursell number H L^2 / d^3 = {:.3g} is above 8 pi^2 / 3 = 26.3: these waves "
          "are too long and high for {} wavemaker theory{}; the paddle will make a different "
          "wave than aimed at",
          path, ursell, order == 2 ? "Madsen's second-order" : "linear",
          order == 2 ? " (its second harmonic is out of its validity)" : " (and for Madsen's)"));
  } else if (wave == "solitary") {
    unused({"period", "ramp", "order", "file"});
    const double H = positive("height", "m");
    const auto p = isph::goring_solitary_path(H, depth, g);
    try {
      m.position[0] = isph::MotionSignal::table(p.t, p.x);
    } catch (const std::invalid_argument&) {
      r.fail(n, path,
             fmt::format("Goring's path has no finite stroke for H = {:g} m, d = {:g} m: "
                         "check their values and units",
                         H, depth));
    }
    stroke = p.x.back();
    aim = fmt::format("a solitary wave H = {:g} m over d = {:g} m (H/d = {:.3g}): "
                      "c = {:.4g} m/s; Goring's piston stroke {:.4g} m over {:.3g} s",
                      H, depth, H / depth, std::sqrt(g * (depth + H)), stroke, p.t.back());
    if (H / depth > isph::kMcCowanRatio)
      s.warnings.push_back(fmt::format("{}: H / d = {:.3g} is above McCowan's 0.78: the wave "
                                       "will break",
                                       path, H / depth));
  } else {
    unused({"height", "period", "ramp", "order", "depth"});
    if (!n["file"]) r.fail(n, path + ".file", "missing: a file wave needs the paddle's trajectory");
    m.position[0] = read_motion_file(r, n["file"], path + ".file", base);
    aim = fmt::format("waves from the trajectory in {}", n["file"]["path"].as<std::string>());
  }
  back += extra, stroke += 2 * extra;
  if (stroke > ahead)
    r.fail(n, path,
           fmt::format("the paddle's stroke {:.4g} m is longer than the water in front "
                       "of it ({:.4g} m): lower the height or lengthen the flume",
                       stroke, ahead));
  if (back > behind)
    r.fail(n["paddle"], path + ".paddle",
           fmt::format("the paddle goes {:.4g} m back, but its container's wall is {:.4g} m "
                       "behind it: move the paddle away from the wall",
                       back, behind));
  s.notes.push_back(fmt::format("wavemaker: a {} making {}", kind, aim));
  c.prescribed.push_back(m);
  s.bodies.push_back(std::move(paddle));
}

void read_damping(const Reader& r, const YAML::Node& n, Scene& s) {
  if (!n.IsSequence()) r.fail(n, "damping", "expected a list of zones {from, to, strength, axis}");
  const std::vector<std::string> axes{"x", "y", "z"};
  for (std::size_t k = 0; k < n.size(); ++k) {
    const auto path = fmt::format("damping.{}", k);
    const auto z = n[k];
    r.keys(z, path, {"axis", "from", "to", "strength"});
    if (!z["from"] || !z["to"]) r.fail(z, path, "a zone needs 'from' and 'to' [m]");
    isph::DampingZone zone;
    if (z["axis"]) {
      const auto a = r.word(z["axis"], path + ".axis", {axes.begin(), axes.begin() + s.config.dim});
      zone.axis = static_cast<int>(std::find(axes.begin(), axes.end(), a) - axes.begin());
    }
    zone.from = r.number(z["from"], path + ".from");
    zone.to = r.number(z["to"], path + ".to");
    r.number(z, path, "strength", zone.strength);
    s.config.damping.push_back(zone);
  }
}

} // namespace scene
