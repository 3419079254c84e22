#pragma once
/// \file reader.hpp
/// The scene reader's parts shared by its files (not installed): a checked walk of a YAML
/// document, and the readers of the blocks that have files of their own.
#include "scene.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <set>
#include <yaml-cpp/yaml.h>

namespace scene {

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
    keys(n, path, std::vector<std::string>(allowed.begin(), allowed.end()));
  }
  void keys(const YAML::Node& n, const std::string& path,
            const std::vector<std::string>& allowed) const {
    if (!n.IsMap()) fail(n, path, "expected a mapping of keys to values");
    std::set<std::string> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar()) fail(kv.first, path, "a key must be a plain name");
      const auto k = kv.first.as<std::string>();
      // yaml-cpp keeps the first of two equal keys: the second would be ignored without a word.
      if (!seen.insert(k).second) fail(kv.first, join(path, k), "given twice");
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
        std::string list;
        for (const auto& a : allowed)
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

  int integer(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (v != std::floor(v) || std::abs(v) > 1e9) fail(n, key, "expected an integer");
    return static_cast<int>(v);
  }

  void integer(const YAML::Node& map, const std::string& path, const char* k, int& out) const {
    if (const auto n = map[k]) out = integer(n, join(path, k));
  }

  bool flag(const YAML::Node& n, const std::string& key) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected true or false");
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

/// The index of the body named `name` among `bodies`, -1 if none is.
inline int find_body(const std::vector<Body>& bodies, const std::string& name) {
  for (std::size_t k = 0; k < bodies.size(); ++k)
    if (bodies[k].name == name) return static_cast<int>(k);
  return -1;
}

/// Loads, places and checks the mesh of body `path` (mesh: {file, unit, scale, rotate, translate,
/// section}); file paths are relative to `base`, the scene file's directory. A placed size far
/// from the particle spacing or far beyond the domain (when given) is taken for a unit mistake.
void read_mesh(const Reader& r, const YAML::Node& m, const std::string& path,
               const std::filesystem::path& base, int dim, double dx, double domain_extent,
               Body& body, std::vector<std::string>& warnings);

/// The mesh of a body given by its bed profile (`bed:` a list of points [x, elevation], or
/// {points, across}; `beach:` {start, slope, level, end, across}: a plane beach rising along +x
/// from (start, level) at `slope`, flat where it reaches the top), the solid under the profile
/// extruded across the flume. The floor, far end, top and sides default to the first container's
/// inside, else the domain's. A wall reaches wall_layers() below the profile's lowest point, soil
/// down to the floor.
void read_bed(const Reader& r, const YAML::Node& b, const std::string& path, const Scene& s,
              Body& body);

/// Body k of the scene (`bodies.k`: name, kind, box or mesh, velocity, open_top, motion); a free
/// structure joins s.config.free_bodies. Meshes are read relative to `base`.
Body read_body(const Reader& r, const YAML::Node& b, std::size_t k,
               const std::filesystem::path& base, Scene& s);

/// A signal read from two columns of a table file, `{path, time, value, start, scale}` at `key`
/// (CSV or whitespace-separated, any lines of text before the numbers; a column by its number
/// from 1 or its header's name): the run's t = 0 is the file's time `start`, the values are
/// multiplied by `scale`; the path is relative to `base`.
isph::MotionSignal read_motion_file(const Reader& r, const YAML::Node& n, const std::string& key,
                                    const std::filesystem::path& base);

/// The `wavemaker:` block: a paddle (a wall body appended to s.bodies, with its prescribed
/// motion) set from the wave it is to make (regular: Biesel's piston or flap; solitary: Goring's
/// piston; file: a piston trajectory), the wave aimed at in s.notes, breaking and validity in
/// s.warnings; an impossible set-up is an error naming its key.
void read_wavemaker(const Reader& r, const YAML::Node& n, const std::filesystem::path& base,
                    Scene& s);

/// The `damping:` list of zones (isph::DampingZone: axis x, y or z, from, to, strength); their
/// values are checked by isph::validate.
void read_damping(const Reader& r, const YAML::Node& n, Scene& s);

/// The `prescribed:` block of body `body` at `path` (x, y, z: positions [m]; angle [rad] about
/// `axis` (3D) through `about`; each a signal: sine, table or file, files relative to `base`); a
/// warning when a table ends before time.end.
isph::PrescribedMotion read_prescribed(const Reader& r, const YAML::Node& n,
                                       const std::string& path, int body,
                                       const std::filesystem::path& base,
                                       const isph::SimulationConfig& c,
                                       std::vector<std::string>& warnings);

/// The `probes:` block (isph::ProbeSettings); its values are checked by isph::validate. A probe's
/// `body` is a scene body's index or name (the wavemaker's paddle is `wavemaker`).
void read_probes(const Reader& r, const YAML::Node& t, const isph::SimulationConfig& c,
                 const std::vector<Body>& bodies, isph::ProbeSettings& out);

} // namespace scene
