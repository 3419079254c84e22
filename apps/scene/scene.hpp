#pragma once
/// \file scene.hpp
/// YAML scenes: parsing with full validation (file, line and key in every message), command-line
/// overrides, and seeding of the particles on the global lattice (through libgeom).
#include "geom/lattice.hpp"
#include "geom/mesh.hpp"
#include "isph/core/config.hpp"
#include "isph/core/particles.hpp"
#include "isph/core/settings.hpp"
#include "isph/io/probes.hpp"
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace scene {

/// A scene that cannot be used; the message names the file, line and key.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A region of the scene, in priority order (an earlier body keeps contested lattice nodes).
struct Body {
  enum class Kind { Water, Soil, Wall, Container, Structure };
  std::string name;
  Kind kind = Kind::Water;
  geom::Box box; ///< the filled box, or the inside of a container
  std::array<double, 3> velocity{0, 0, 0};
  bool open_top = true; ///< containers only
  /// A body given by a closed mesh instead of a box (checked, repaired, placed in metres);
  /// 2D scenes use its section by the plane z = section.
  std::optional<geom::TriangleMesh> mesh;
  std::filesystem::path mesh_file;
  double section = 0.0;
};

/// A particle position as a lattice point (z = 0 in 2D).
template <int D>
geom::Point to_point(const isph::Vec<D>& x) {
  geom::Point q{0, 0, 0};
  for (int a = 0; a < D; ++a)
    q[a] = x[a];
  return q;
}

/// Frames rendered while the run goes (`render:` block); the renderer lives in apps/render.
struct RenderBlock {
  bool enabled = false;
  std::string color = "phase";    ///< phase | velocity | pressure | concentration | stress
  int width = 1280, height = 720; ///< pixels
  std::array<double, 2> range{0.0,
                              0.0}; ///< colour-bar range; required for velocity, pressure, stress
  std::filesystem::path dir;        ///< empty: renders/<output directory name>
  /// `camera:` the region framed (lo, hi: 2 or 3 numbers; absent: the first frame's bounding
  /// box) and the 3D camera's azimuth and elevation [deg] and zoom.
  bool region_given = false;
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  double azimuth = -30.0, elevation = 25.0, zoom = 1.0;
  bool surfaces = true; ///< 3D: the water and the soil as surfaces (false: spheres)
  int walls = -1;       ///< walls drawn: 1, 0, or -1 in 2D only (in 3D they hide the flow)
};

/// Free-surface and bed profiles along x (`profiles:` block): a time series of the front, the
/// eroded area and the soil mass at every output frame, and the profiles at the listed times.
struct ProfilesBlock {
  bool enabled = false;
  std::vector<double> times; ///< [s], each a multiple of time.output_interval
  double bin = 0.0;          ///< bin width along x [m]; 0: dx
};

/// When `isph run` writes DIR/checkpoint.isph (`checkpoint:` block; also at the end of the run
/// and on SIGINT/SIGTERM): every `every_steps` steps (0: not by steps) and every `every_minutes`
/// minutes of wall time (0: not by time).
struct CheckpointBlock {
  int every_steps = 0;
  double every_minutes = 30.0;
};

/// What DIR/metrics.csv measures (`metrics:` block, apps/isph/metrics.hpp).
struct MetricsBlock {
  std::string structure;              ///< the structure body judged; empty: the first one
  bool behind_given = false;          ///< else from its landward face to the domain's end
  std::array<double, 2> behind{0, 0}; ///< x range of the scour and overtopping window [m]
};

struct Scene {
  std::filesystem::path file;
  RenderBlock render;
  CheckpointBlock checkpoint;
  ProfilesBlock profiles;
  isph::ProbeSettings probes;
  MetricsBlock metrics;
  isph::SimulationConfig config;
  std::vector<Body> bodies;
  bool domain_given = false;
  std::string resolved_yaml;         ///< the scene as run, overrides applied
  std::vector<std::string> warnings; ///< repairs made to meshes, for the log
  std::vector<std::string> notes;    ///< what the scene made for the user (a wavemaker's wave)
};

/// Reads and validates a scene. `overrides` are "key.path=value" strings (YAML values), applied
/// before validation; list items are addressed by index (bodies.1.velocity=[1,0]).
Scene load_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});

/// The particle spacing dx of a scene file (a run's scene.yaml, whose meshes lie elsewhere), read
/// without its bodies; nothing when the file is missing or unreadable or gives no dx. Throws
/// SceneError when the dx it gives is not a positive number.
std::optional<double> scene_dx(const std::filesystem::path& file);

/// Same, from YAML text (`name` stands for the file in messages).
Scene parse_scene(const std::string& text, const std::string& name,
                  const std::vector<std::string>& overrides = {});

/// Seeds the particles of every body on one lattice, in the priority structure > wall and
/// container (enough layers to cover the kernel support) > soil > water: a later body never
/// duplicates a node of an earlier one. Each particle records its body (`Particles::body`). Sets
/// the domain to the particles' bounding box with margins unless the scene gave one.
template <int D>
isph::Particles<D> seed_particles(Scene& s);

/// The settings of the app's own blocks (render, profiles, checkpoint), declared once as libisph
/// declares the run's (isph::simulation_settings): read, bounded and printed from this table.
const std::vector<isph::Setting<Scene>>& scene_settings();

} // namespace scene

/// The scene's words for the body kinds.
template <>
struct isph::Words<scene::Body::Kind> {
  using K = scene::Body::Kind;
  static constexpr std::array<std::pair<const char*, K>, 5> table{{{"water", K::Water},
                                                                   {"soil", K::Soil},
                                                                   {"wall", K::Wall},
                                                                   {"container", K::Container},
                                                                   {"structure", K::Structure}}};
};
