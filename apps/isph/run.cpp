#include "run.hpp"
#include "isph/output.hpp"
#include "isph/profiles.hpp"
#include "isph/simulation.hpp"
#include "metrics.hpp"
#include "render_run.hpp"
#include "scene.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <omp.h>
#include <unistd.h>

namespace app {

namespace fs = std::filesystem;

namespace {

std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  return t >= 3600 ? fmt::format("{}:{:02d}:{:02d}", t / 3600, (t / 60) % 60, t % 60)
                   : fmt::format("{:02d}:{:02d}", t / 60, t % 60);
}

/// Progress on a terminal (one rewritten line) or plain log lines every 10 s otherwise.
class Progress {
public:
  Progress(double end, bool quiet) : end_(end), quiet_(quiet), tty_(isatty(STDERR_FILENO)) {}

  void update(const isph::StepStats& s, bool force = false) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (!force && since < (tty_ ? 0.25 : 10.0)) return;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = (s.step - last_step_) / std::max(since, 1e-9);
    const double eta = s.time > 0 ? elapsed * (end_ - s.time) / s.time : -1;
    const auto line =
        fmt::format("t = {:.4f} / {:.4g} s  step {}  dt {:.2e} s  {:.1f} steps/s  "
                    "PPE {} it  ETA {}",
                    s.time, end_, s.step, s.dt, rate, s.ppe.iterations, clock_text(eta));
    if (tty_)
      fmt::print(stderr, "\r{:<100}", line);
    else
      fmt::print(stderr, "{}\n", line);
    last_ = now;
    last_step_ = s.step;
  }
  void done() {
    if (tty_ && !quiet_) fmt::print(stderr, "\n");
  }

private:
  double end_;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_ = start_;
  long last_step_ = 0;
};

/// The particles as a frame for the renderer (what FrameWriter writes).
template <int D>
isph::FrameData to_frame(const isph::Particles<D>& P, double time,
                         const std::vector<double>& concentration) {
  isph::FrameData f;
  f.time = time;
  const std::size_t n = P.size();
  f.x.assign(n, {0, 0, 0});
  f.v.assign(n, {0, 0, 0});
  f.stress.assign(n, {0, 0, 0, 0, 0, 0});
  f.p = P.p;
  f.id = P.id;
  f.body = P.body;
  f.concentration = concentration;
  f.phase.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < D; ++a) {
      f.x[i][a] = P.x[i][a];
      f.v[i][a] = P.v[i][a];
    }
    if (i < P.stress.size()) f.stress[i] = isph::voigt<D>(P.stress[i]);
    f.phase[i] = static_cast<int>(P.phase[i]);
  }
  return f;
}

/// The structures' meshes where they stand at t = 0 (a box body as its box), for the renderer.
std::vector<render::BodyMesh> structure_meshes(const scene::Scene& sc) {
  std::vector<render::BodyMesh> out;
  for (std::size_t k = 0; k < sc.bodies.size(); ++k) {
    const auto& b = sc.bodies[k];
    if (b.kind != scene::Body::Kind::Structure) continue;
    out.push_back({static_cast<int>(k), b.mesh ? *b.mesh : geom::box_mesh(b.box)});
  }
  return out;
}

/// Renders each output frame while the run goes, when the scene has a `render:` block.
class LiveRender {
public:
  LiveRender(const scene::Scene& sc, const fs::path& out, double dx) : block_(sc.render) {
    const auto& b = sc.render;
    if (!b.enabled) return;
    dir_ = b.dir.empty() ? fs::path("renders") / fs::absolute(out).filename() : b.dir;
    fs::create_directories(dir_);
    style_.width = b.width;
    style_.height = b.height;
    style_.color = render::parse_color(b.color);
    style_.dx = dx;
    style_.value_min = b.range[0];
    style_.value_max = b.range[1];
    drawing_.meshes = structure_meshes(sc);
    drawing_.dx = dx;
    drawing_.profiles = sc.profiles.enabled;
    renderer_ = std::make_unique<render::Renderer>(b.width, b.height);
  }
  template <int D>
  void frame(const isph::Simulation<D>& sim, int k) {
    if (!renderer_) return;
    const auto f = to_frame(sim.particles(), sim.time(), sim.soil_concentration());
    if (k == 0) {
      drawing_.first = f;
      view_ = render::frame_view(f);
      if (block_.region_given) view_.lo = block_.lo, view_.hi = block_.hi;
      view_.azimuth_deg = block_.azimuth;
      view_.elevation_deg = block_.elevation;
      view_.zoom = block_.zoom;
    }
    render::write_png(dir_ / fmt::format("frame_{:05d}.png", k),
                      drawing_.draw(*renderer_, f, view_, style_));
  }
  const fs::path& dir() const { return dir_; }

private:
  scene::RenderBlock block_;
  fs::path dir_;
  render::Style style_;
  render::View view_;
  render::RunDrawing drawing_;
  std::unique_ptr<render::Renderer> renderer_;
};

/// Writes `a` to `file` through a temporary file renamed into place, so that a killed run never
/// leaves a half-written file.
void write_atomically(const fs::path& file, const std::string& a) {
  const fs::path tmp = file.string() + ".tmp";
  {
    std::ofstream f(tmp);
    f << a;
    if (!f) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
  }
  fs::rename(tmp, file);
}

/// The `profiles:` block's outputs in DIR/profiles: series.csv (one row per output frame: front,
/// eroded and deposited area against the initial bed, deepest erosion, soil mass and count) and
/// t_<time>.csv (x, free surface, bed, initial bed) at the listed times.
class ProfileLog {
public:
  template <int D>
  ProfileLog(const scene::ProfilesBlock& b, const fs::path& out, const isph::Simulation<D>& sim)
      : block_(b), dx_(sim.config().dx), bin_(b.bin > 0 ? b.bin : sim.config().dx),
        x_lo_(sim.domain().lo[0]), x_hi_(sim.domain().hi[0]), up_(sim.config().vertical_axis()) {
    if (!b.enabled) return;
    dir_ = out / "profiles";
    fs::create_directories(dir_);
    initial_ = isph::height_profile(sim.particles(), x_lo_, x_hi_, bin_, dx_, up_);
    series_.open(dir_ / "series.csv");
    series_ << "# front: right edge of the last bin (width " << bin_
            << " m) with water at least dx deep; areas per unit width [m^2] against the bed at "
               "t = 0; soil mass [kg, or kg/m in 2D]\n"
               "time,front_x,eroded_area,deposited_area,max_erosion_depth,soil_mass,"
               "soil_particles\n";
    frame(sim.particles(), 0.0);
  }

  template <int D>
  void frame(const isph::Particles<D>& P, double time) {
    if (!block_.enabled) return;
    const auto now = isph::height_profile(P, x_lo_, x_hi_, bin_, dx_, up_);
    const auto change = isph::bed_change(initial_, now);
    long double mass = 0.0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.phase[i] == isph::Phase::Soil) {
        mass += P.m[i];
        ++count;
      }
    series_ << fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.12g},{}\n", time,
                           isph::front_position(now, dx_), change.eroded, change.deposited,
                           change.max_depth, static_cast<double>(mass), count);
    series_.flush();
    for (double t : block_.times) {
      if (std::abs(t - time) > 1e-9 * std::max(1.0, t)) continue;
      std::string csv = fmt::format("# t = {} s; heights [m], NaN where the bin is empty\n"
                                    "x,surface,bed,initial_bed\n",
                                    t);
      for (std::size_t k = 0; k < now.surface.size(); ++k)
        csv += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g}\n", now.x(k), now.surface[k], now.bed[k],
                           initial_.bed[k]);
      write_atomically(dir_ / fmt::format("t_{:.3f}.csv", t), csv);
    }
  }

private:
  scene::ProfilesBlock block_;
  double dx_, bin_, x_lo_, x_hi_;
  int up_;
  fs::path dir_;
  isph::HeightProfile initial_;
  std::ofstream series_;
};

template <int D>
int run_dim(scene::Scene& sc, const fs::path& out, bool quiet) {
  auto particles = scene::seed_particles<D>(sc);
  for (const auto& w : sc.warnings)
    if (!quiet) fmt::print(stderr, "isph: warning: {}\n", w);
  isph::Simulation<D> sim(sc.config, std::move(particles));
  const auto& cfg = sim.config();
  fs::create_directories(out);
  {
    std::ofstream f(out / "scene.yaml");
    f << "# scene as run (overrides applied), from " << sc.file.string() << "\n"
      << sc.resolved_yaml;
  }
  render::write_structure_meshes(out, structure_meshes(sc));
  isph::FrameWriter frames(out);
  isph::DiagnosticsLog diag(out / "diagnostics.csv");
  frames.write(sim.particles(), 0.0, sim.soil_concentration());
  LiveRender live(sc, out, cfg.dx);
  live.frame(sim, 0);
  ProfileLog profiles(sc.profiles, out, sim);
  MetricsLog<D> metrics(sc, out, sim);
  if (!quiet)
    fmt::print(stderr, "isph: {}D, {} particles, dx = {} m, h = {} m, end {} s, {} threads -> {}\n",
               D, sim.particles().size(), cfg.dx, cfg.h(), cfg.time.end, omp_get_max_threads(),
               out.string());
  Progress progress(cfg.time.end, quiet);
  const double end = cfg.time.end, interval = cfg.time.output_interval;
  long frame = 1;
  isph::StepStats s;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    while (sim.time() < end * (1 - 1e-12)) {
      const double next = std::min(end, frame * interval);
      s = sim.step(next - sim.time());
      diag.row(s);
      if (sim.time() >= next * (1 - 1e-12)) {
        frames.write(sim.particles(), sim.time(), sim.soil_concentration());
        live.frame(sim, frames.frames() - 1);
        profiles.frame(sim.particles(), sim.time());
        metrics.frame(sim.time());
        diag.flush();
        ++frame;
      }
      progress.update(s);
    }
  } catch (const isph::BlowUp& e) {
    progress.done();
    diag.flush();
    std::ofstream(out / "blowup.txt") << e.what() << "\n";
    fmt::print(stderr,
               "isph: run stopped: {}\nisph: the last good frame (t = {:.6g} s) is kept in {}\n",
               e.what(), (frames.frames() - 1) * interval, out.string());
    return BlowUpCode;
  }
  progress.update(s, true);
  progress.done();
  metrics.finish();
  if (!quiet)
    fmt::print(stderr, "isph: done, {} steps, {} frames, {:.1f} s wall{}\n", sim.steps(),
               frames.frames(),
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
               live.dir().empty() ? "" : "; images in " + live.dir().string());
  return Ok;
}

} // namespace

int run(const RunOptions& opt) {
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  scene::Scene sc;
  auto overrides = opt.overrides;
  if (opt.end_time >= 0) overrides.push_back(fmt::format("time.end={}", opt.end_time));
  try {
    sc = scene::load_scene(opt.scene, overrides);
  } catch (const scene::SceneError& e) {
    fmt::print(stderr, "isph: {}\n", e.what());
    return InputError;
  }
  const fs::path out = opt.out.empty() ? fs::path("runs") / opt.scene.stem() : opt.out;
  try {
    return sc.config.dim == 2 ? run_dim<2>(sc, out, opt.quiet) : run_dim<3>(sc, out, opt.quiet);
  } catch (const scene::SceneError& e) {
    fmt::print(stderr, "isph: {}\n", e.what());
    return InputError;
  } catch (const isph::ConfigError& e) {
    fmt::print(stderr, "isph: {}: {}\n", opt.scene.string(), e.what());
    return InputError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "isph: {}\n", e.what());
    return RuntimeFailure;
  }
}

} // namespace app
