#include "run.hpp"
#include "isph/core/seconds_since.hpp"
#include "isph/core/state_archive.hpp"
#include "isph/io/output.hpp"
#include "isph/io/profiles.hpp"
#include "isph/linear/mpi_session.hpp"
#include "isph/scheme/time_loop.hpp"
#include "isph/version.hpp"
#include "metrics.hpp"
#include "render_run.hpp"
#include "run_json.hpp"
#include "run_view.hpp"
#include "scene.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <fmt/format.h>
#include <fstream>
#include <omp.h>
#include <unistd.h>

namespace app {

namespace fs = std::filesystem;

namespace {

/// The checkpoint's layout version (the "isph run" section); bump when the layout changes.
constexpr int checkpoint_version = 5; // 5: the pressure sensors' histories

volatile std::sig_atomic_t stop_signal = 0;
extern "C" void on_stop_signal(int sig) {
  stop_signal = sig;
}

std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0) return "--:--";
  const long t = std::lround(s);
  return t >= 3600 ? fmt::format("{}:{:02d}:{:02d}", t / 3600, (t / 60) % 60, t % 60)
                   : fmt::format("{:02d}:{:02d}", t / 60, t % 60);
}

/// Progress on a terminal (one rewritten line) or plain log lines every 10 s otherwise.
class Progress {
public:
  /// `begin`: the simulated time this process starts from (a restarted run's checkpoint).
  /// `removed`: the particles removed before `begin` (told already).
  Progress(double begin, double end, bool quiet, int dimensions, std::size_t removed)
      : begin_(begin), end_(end), quiet_(quiet), tty_(isatty(STDERR_FILENO)),
        dimensions_(dimensions), removed_(removed) {}

  void update(const isph::StepStats& s, bool force = false) {
    if (s.removed_particles > removed_ && !told_removal_) { // once, quiet or not
      fmt::print(stderr,
                 "{}isph: t = {:.4f} s: fluid leaves through the domain's open top: removed "
                 "and counted from here on (diagnostics.csv: removed_particles, "
                 "removed_mass)\n",
                 tty_ && !quiet_ ? "\n" : "", s.time);
      told_removal_ = true;
    }
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (!force && since < (tty_ ? 0.25 : 10.0)) return;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = (s.step - last_step_) / std::max(since, 1e-9);
    const double eta = s.time > begin_ ? elapsed * (end_ - s.time) / (s.time - begin_) : -1;
    const auto line = fmt::format(
        "t = {:.4f} / {:.4g} s  step {}  dt {:.2e} s  {:.1f} steps/s  PPE {} it  ETA {}{}", s.time,
        end_, s.step, s.dt, rate, s.ppe.iterations, clock_text(eta),
        s.removed_particles > 0 ? fmt::format("  removed {}", s.removed_particles) : "");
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
  /// The removed fluid of the run, `s` its last step's (nothing when none was removed).
  void removed(const isph::StepStats& s) const {
    if (s.removed_particles > 0)
      fmt::print(stderr,
                 "isph: {} particle(s) ({:.4g} kg{}) left through the domain's open top and were "
                 "removed\n",
                 s.removed_particles, s.removed_mass, dimensions_ == 2 ? "/m" : "");
  }

private:
  double begin_, end_;
  bool quiet_, tty_;
  int dimensions_;
  std::size_t removed_; ///< particles removed before this process began
  bool told_removal_ = false;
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
  /// Takes the run's first frame (what the structures' poses and the initial bed are measured
  /// from) and the view.
  template <int D>
  void begin(const RunView<D>& sim) {
    if (!renderer_) return;
    drawing_.first = to_frame(sim.particles(), sim.time(), sim.soil_concentration());
    const bool three_d = render::frame_view(drawing_.first).three_d;
    style_.walls = render::walls_drawn(block_.walls, three_d);
    view_ =
        render::flow_view(drawing_.first, render::flow_top(drawing_.first, three_d), style_.walls);
    if (block_.region_given) view_.lo = block_.lo, view_.hi = block_.hi;
    style_.surfaces = block_.surfaces;
    view_.azimuth_deg = block_.azimuth;
    view_.elevation_deg = block_.elevation;
    view_.zoom = block_.zoom;
  }
  template <int D>
  void frame(const RunView<D>& sim, int k) {
    if (!renderer_) return;
    const auto f = to_frame(sim.particles(), sim.time(), sim.soil_concentration());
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
  /// `sim` at t = 0; `resume` (else null): a checkpoint's reader at this log's state.
  template <int D>
  ProfileLog(const scene::ProfilesBlock& b, const fs::path& out, const RunView<D>& sim,
             isph::StateReader* resume)
      : block_(b), dx_(sim.config().dx), bin_(b.bin > 0 ? b.bin : sim.config().dx),
        x_lo_(sim.domain().lo[0]), x_hi_(sim.domain().hi[0]), up_(sim.config().vertical_axis()) {
    const std::uint64_t resume_bytes = resume ? resume->value<std::uint64_t>() : 0;
    if (!b.enabled) return;
    dir_ = out / "profiles";
    fs::create_directories(dir_);
    initial_ = isph::height_profile(sim.particles(), x_lo_, x_hi_, bin_, dx_, up_);
    if (resume) {
      series_ = std::make_unique<isph::CsvLog>(dir_ / "series.csv", resume_bytes);
      return;
    }
    series_ = std::make_unique<isph::CsvLog>(dir_ / "series.csv",
                                             fmt::format("{}\n", fmt::join(series_columns, ",")));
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
    series_->row(fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.12g},{}\n", time,
                             isph::front_position(now, dx_), change.eroded, change.deposited,
                             change.max_depth, static_cast<double>(mass), count));
    series_->flush();
    for (double t : block_.times) {
      if (std::abs(t - time) > 1e-9 * std::max(1.0, t)) continue;
      std::string csv = fmt::format("{}\n", fmt::join(profile_columns, ","));
      for (std::size_t k = 0; k < now.surface.size(); ++k)
        csv += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g}\n", now.x(k), now.surface[k], now.bed[k],
                           initial_.bed[k]);
      write_atomically(dir_ / fmt::format("t_{:.3f}.csv", t), csv);
    }
  }

  /// What series.csv and t_T.csv hold, for run.json (nothing without profiles).
  void describe(int dimensions, std::vector<CsvDescription>& csvs) const {
    if (!block_.enabled) return;
    csvs.push_back(
        {"profiles/series.csv",
         fmt::format(
             "one row per output frame; front: the right edge of the last bin (width {:g} "
             "m) with water at least dx deep; areas of the cross-section against the bed at t = "
             "0{}",
             bin_, dimensions == 2 ? "" : " (heights pooled across the flume)"),
         series_columns,
         {"s", "m", "m^2", "m^2", "m", dimensions == 2 ? "kg/m" : "kg", ""}});
    csvs.push_back({"profiles/t_T.csv",
                    fmt::format("at each of profiles.times T: the heights over bins of {:g} m "
                                "along x, NaN where the bin is empty",
                                bin_),
                    profile_columns,
                    {"m", "m", "m", "m"}});
  }

  /// The series' length, for a checkpoint (the reader of the resuming constructor reads it).
  void save(isph::StateWriter& w) const { w.value<std::uint64_t>(series_ ? series_->bytes() : 0); }

private:
  inline static const std::vector<std::string> series_columns{
      "time",      "front_x",       "eroded_area", "deposited_area", "max_erosion_depth",
      "soil_mass", "soil_particles"};
  inline static const std::vector<std::string> profile_columns{"x", "surface", "bed",
                                                               "initial_bed"};
  scene::ProfilesBlock block_;
  double dx_, bin_, x_lo_, x_hi_;
  int up_;
  fs::path dir_;
  isph::HeightProfile initial_;
  std::unique_ptr<isph::CsvLog> series_; ///< DIR/profiles/series.csv; null without profiles
};

/// When the probes' rows fall: at t = 0 and at the first step at or after each multiple of
/// probes.interval (every step for 0).
struct ProbeClock {
  double interval = 0.0;
  double next = 0.0; ///< the time of the next row
  bool due(double t) const { return t >= next * (1 - 1e-12); }
  void advance(double t) {
    next = interval > 0.0 ? (std::floor(t / interval * (1 + 1e-12)) + 1) * interval : 0.0;
  }
};

/// The `probes:` block's output, DIR/probes.csv: a row at t = 0 and at the first step at or after
/// each multiple of probes.interval (every step for 0), the columns of isph::Probes.
template <int D>
class ProbeLog {
public:
  /// `sim` at t = 0; `resume` (else null): a checkpoint's reader at this log's state.
  ProbeLog(const isph::ProbeSettings& s, const fs::path& out, RunView<D>& sim,
           isph::StateReader* resume)
      : probes_(s, sim.config()), clock_{s.interval} {
    const std::uint64_t resume_bytes = resume ? resume->value<std::uint64_t>() : 0;
    if (resume) resume->value(clock_.next);
    if (resume) probes_.restore(*resume);
    if (s.empty()) return;
    if (resume) {
      log_ = std::make_unique<isph::CsvLog>(out / "probes.csv", resume_bytes);
      return;
    }
    log_ = std::make_unique<isph::CsvLog>(out / "probes.csv",
                                          fmt::format("{}\n", fmt::join(logged_columns(), ",")));
    step(sim);
  }
  ProbeClock& clock() { return clock_; }
  /// What probes.csv holds, for run.json (nothing without probes).
  void describe(std::vector<CsvDescription>& csvs) const {
    if (!log_) return;
    auto units = probes_.units();
    units.insert(units.begin(), "s");
    csvs.push_back({"probes.csv",
                    fmt::format("a row at t = 0 and at the first step at or after each multiple "
                                "of probes.interval: pressure (with its mean over "
                                "probes.response_time and its impulse since t = 0), velocity, "
                                "gauge elevation, load force and moment{}",
                                D == 2 ? " (per metre of width)" : ""),
                    logged_columns(), units});
  }
  void step(RunView<D>& sim) {
    if (!log_ || !clock_.due(sim.time())) return;
    std::string row = fmt::format("{:.9g}", sim.time());
    for (const double v : probes_.row(sim.time(), sim.context()))
      row += fmt::format(",{:.9g}", v);
    log_->row(row + "\n");
    clock_.advance(sim.time());
  }
  void flush() {
    if (log_) log_->flush();
  }
  /// The log's length and the next row's time, for a checkpoint.
  void save(isph::StateWriter& w) {
    flush();
    w.value<std::uint64_t>(log_ ? log_->bytes() : 0);
    w.value(clock_.next);
    probes_.save(w);
  }

private:
  /// probes.csv's columns: the time, then the probes'.
  std::vector<std::string> logged_columns() const {
    auto columns = probes_.columns();
    columns.insert(columns.begin(), "time");
    return columns;
  }
  isph::ProbeSeries<D> probes_;
  ProbeClock clock_;
  std::unique_ptr<isph::CsvLog> log_; ///< DIR/probes.csv; null without probes
};

/// When the output frames fall: every time.output_interval, and at time.end.
struct FrameClock {
  explicit FrameClock(const isph::SimulationConfig& config) : cfg(config) {}
  /// The time of the next output frame.
  double next_output() const {
    return std::min(cfg.time.end, next_frame * cfg.time.output_interval);
  }
  bool due(double t) const { return t >= next_output() * (1 - 1e-12); }
  /// After a restart at time t: a restart whose time.output_interval was changed (--set) goes on
  /// with the first multiple of the new interval not yet due, instead of the frame count's
  /// (which could lie behind the restored time).
  void resumed(double t) {
    const double interval = cfg.time.output_interval;
    const auto past = [&](long k) { return t >= k * interval * (1 - 1e-12); }; // as step()
    if (past(next_frame) || !past(next_frame - 1))
      next_frame = static_cast<long>(std::floor(t / (interval * (1 - 1e-12)))) + 1;
  }
  const isph::SimulationConfig& cfg;
  long next_frame = 1;
};

/// The run's outputs but the frames (rank 0's over several ranks) and its checkpoint,
/// DIR/checkpoint.isph: the scene as run, the thread, rank and frame counts, the outputs' state
/// (log lengths, the metrics so far; one text, which the other ranks read past) and the
/// simulation's state.
template <int D>
class RunOutputs {
public:
  /// `sim` at t = 0; `frames`: the run's, frame 0 written unless resumed; `resume` (else null): a
  /// reader of the checkpoint's outputs' state.
  RunOutputs(scene::Scene& sc, const fs::path& out, isph::Simulation<D>& sim, RunView<D>& view,
             isph::FrameWriter& frames, isph::StateReader* resume)
      : sc_(sc), out_(out), sim_(sim), view_(view), frames_(frames), clock_(sim.config()) {
    // An earlier run's diagnosis would contradict this run's outputs (a restart's included: a
    // blow-up writes it again).
    fs::remove(out / "blowup.txt");
    write_atomically(out / "scene.yaml",
                     fmt::format("# scene as run by isph {} ({}), overrides applied, from {}\n{}",
                                 isph::version(), isph::revision(), sc.file.string(),
                                 sc.resolved_yaml));
    if (resume) {
      resume->expect("outputs");
      resume->value(clock_.next_frame);
      diag_ = std::make_unique<isph::DiagnosticsLog>(out / "diagnostics.csv",
                                                     resume->value<std::uint64_t>());
    } else {
      render::write_structure_meshes(out, structure_meshes(sc));
      diag_ = std::make_unique<isph::DiagnosticsLog>(out / "diagnostics.csv");
    }
    live_ = std::make_unique<LiveRender>(sc, out, sim.config().dx);
    live_->begin(view);
    profiles_ = std::make_unique<ProfileLog>(sc.profiles, out, view, resume);
    probes_ = std::make_unique<ProbeLog<D>>(sc.probes, out, view, resume);
    metrics_ = std::make_unique<MetricsLog<D>>(sc, out, view, resume);
    write_atomically(out / "run.json", run_json(fs::absolute(sc.file).string(), csvs()));
    if (!resume) live_->frame(view, 0);
  }

  /// What the run's CSVs hold (run.json).
  std::vector<CsvDescription> csvs() const {
    std::vector<CsvDescription> all{
        {"diagnostics.csv",
         "one row per step: the step's state, the PPE's and the viscous solve's work, and the "
         "wall time of its phases",
         isph::DiagnosticsLog::columns(), isph::DiagnosticsLog::units(D)}};
    profiles_->describe(D, all);
    probes_->describe(all);
    metrics_->describe(all);
    return all;
  }

  /// After the simulation's state is restored (FrameClock::resumed).
  void resumed() { clock_.resumed(sim_.time()); }
  FrameClock& clock() { return clock_; }
  ProbeClock& probe_clock() { return probes_->clock(); }
  /// Logs a step, and what goes with a frame when it landed on an output time (the frame written
  /// and, over several ranks, the view gathered by the caller).
  void step(const isph::StepStats& s) {
    diag_->row(s);
    probes_->step(view_);
    if (!clock_.due(sim_.time())) return;
    live_->frame(view_, frames_.frames() - 1);
    profiles_->frame(view_.particles(), sim_.time());
    metrics_->frame(sim_.time());
    diag_->flush();
    probes_->flush();
    ++clock_.next_frame;
  }
  /// Collective over several ranks (the simulation's save(); see write_checkpoint()).
  void checkpoint(int ranks) {
    diag_->flush();
    isph::StateWriter own;
    own.section("outputs");
    own.value(clock_.next_frame);
    own.value(diag_->bytes());
    profiles_->save(own);
    probes_->save(own);
    metrics_->save(own);
    isph::StateWriter w;
    w.section("isph run");
    w.value(checkpoint_version);
    w.text(fs::absolute(sc_.file).string());
    w.text(sc_.resolved_yaml);
    w.value(omp_get_max_threads());
    w.value(ranks);
    w.value(frames_.frames());
    w.text(own.bytes());
    sim_.save(w);
    isph::write_state_file(out_ / "checkpoint.isph", w.bytes());
    checkpoint_time_ = sim_.time();
  }
  void finish() { metrics_->finish(); }
  void flush() {
    diag_->flush();
    probes_->flush();
  }
  int frames() const { return frames_.frames(); }
  double last_frame_time() const { return frames_.last_time(); }
  /// The simulated time of the last checkpoint written (< 0: none by this process).
  double checkpoint_time() const { return checkpoint_time_; }
  const fs::path& images() const { return live_->dir(); }

private:
  scene::Scene& sc_;
  fs::path out_;
  isph::Simulation<D>& sim_;
  RunView<D>& view_;
  isph::FrameWriter& frames_;
  FrameClock clock_;
  double checkpoint_time_ = -1.0;
  std::unique_ptr<isph::DiagnosticsLog> diag_;
  std::unique_ptr<LiveRender> live_;
  std::unique_ptr<ProfileLog> profiles_;
  std::unique_ptr<ProbeLog<D>> probes_;
  std::unique_ptr<MetricsLog<D>> metrics_;
};

/// SIGINT and SIGTERM set stop_signal while a run steps (the loop then checkpoints and stops).
class StopSignals {
public:
  StopSignals() {
    stop_signal = 0;
    int_ = std::signal(SIGINT, on_stop_signal);
    term_ = std::signal(SIGTERM, on_stop_signal);
  }
  ~StopSignals() {
    std::signal(SIGINT, int_);
    std::signal(SIGTERM, term_);
  }

private:
  void (*int_)(int), (*term_)(int);
};

/// Whether any rank was sent a stop signal (every rank stops at the same step). Collective over
/// several ranks.
template <int D>
bool stop_requested(const isph::Simulation<D>& sim) {
  const bool here = stop_signal != 0;
  return sim.ranks() ? sim.ranks()->any(here) : here;
}

/// Writes DIR/checkpoint.isph from rank 0; collective over several ranks, where the others only
/// take part in gathering the simulation's state.
template <int D>
void write_checkpoint(RunOutputs<D>* outputs, const isph::Simulation<D>& sim, int ranks) {
  if (outputs) return outputs->checkpoint(ranks);
  isph::StateWriter unused;
  sim.save(unused);
}

/// Whether rank 0 reads every rank's particles at each frame: for the renders, the profiles and the
/// metrics (of a structure or of moving bodies).
bool frames_read_on_root(const scene::Scene& sc) {
  const auto structure = [](const scene::Body& b) {
    return b.kind == scene::Body::Kind::Structure;
  };
  return sc.render.enabled || sc.profiles.enabled ||
         std::any_of(sc.bodies.begin(), sc.bodies.end(), structure) ||
         !sc.config.free_bodies.empty() || !sc.config.prescribed.empty();
}

/// What a restart continues from: the checkpoint's reader at the simulation's state, one of its
/// outputs' state (rank 0's only, else null) and the frames it follows.
struct Resume {
  isph::StateReader* simulation = nullptr;
  isph::StateReader* outputs = nullptr;
  int frames = 0;
};

template <int D>
int run_dim(scene::Scene& sc, const fs::path& out, bool quiet, const Resume& from, MPI_Comm comm,
            int rank, int ranks) {
  isph::StateReader* resume = from.simulation;
  const bool root = rank == 0;
  quiet = quiet || !root;
  auto particles = scene::seed_particles<D>(sc);
  // Each rank seeds the whole scene alike and keeps its share; the Simulation partitions them.
  if (ranks > 1) particles = isph::share_of_seeded(particles, comm);
  for (const auto& note : sc.notes)
    if (!quiet && !resume) fmt::print(stderr, "isph: {}\n", note);
  for (const auto& w : sc.warnings)
    if (!quiet && !resume) fmt::print(stderr, "isph: warning: {}\n", w);
  isph::Simulation<D> sim(sc.config, std::move(particles), ranks > 1 ? comm : MPI_COMM_NULL);
  const auto& cfg = sim.config();
  RunView<D> view(sim);
  view.gather();
  // Every rank writes its particles into the frames (parallel HDF5); rank 0 the other outputs,
  // from the gathered view; the others keep time.
  const MPI_Comm writers = ranks > 1 ? comm : MPI_COMM_NULL;
  auto frames = resume ? std::make_unique<isph::FrameWriter>(out, from.frames, writers)
                       : std::make_unique<isph::FrameWriter>(out, writers);
  const auto write_frame = [&] {
    frames->write(sim.particles(), sim.time(), sim.soil_concentration(), sim.owned());
  };
  if (!resume) write_frame();
  std::unique_ptr<RunOutputs<D>> outputs =
      root ? std::make_unique<RunOutputs<D>>(sc, out, sim, view, *frames, from.outputs) : nullptr;
  const bool gather_frames = frames_read_on_root(sc);
  // The other ranks keep the frames' and the probes' times, to gather the particles with rank 0.
  FrameClock own_clock(cfg);
  FrameClock& clock = outputs ? outputs->clock() : own_clock;
  ProbeClock own_probe_clock{sc.probes.interval};
  own_probe_clock.advance(sim.time()); // rank 0's log wrote its row at t = 0
  ProbeClock& probe_clock = outputs ? outputs->probe_clock() : own_probe_clock;
  if (resume) {
    sim.restore(*resume);
    if (outputs) outputs->resumed();
    if (!resume->done() || (from.outputs && !from.outputs->done()))
      throw isph::StateError(resume->fmt("longer than the state it holds (another version?)"));
    if (ranks > 1) { // the other ranks keep rank 0's clocks
      MPI_Bcast(&clock.next_frame, 1, MPI_LONG, 0, comm);
      MPI_Bcast(&probe_clock.next, 1, MPI_DOUBLE, 0, comm);
    }
  }
  if (!quiet)
    fmt::print(stderr,
               "isph: {}D, {} particles, dx = {} m, h = {} m, {} {} s, end {} s, {}{} "
               "threads -> {}\n",
               D, view.particles().size(), cfg.dx, cfg.h(), resume ? "from" : "start", sim.time(),
               cfg.time.end, ranks > 1 ? fmt::format("{} ranks x ", ranks) : "",
               omp_get_max_threads(), out.string());
  Progress progress(sim.time(), cfg.time.end, quiet, D, sim.removed_particles());
  const auto& every = sc.checkpoint;
  const bool probes = !sc.probes.empty();
  isph::StepStats s;
  const auto t0 = std::chrono::steady_clock::now();
  auto last_checkpoint = t0;
  const StopSignals signals;
  bool stopped = false;
  try {
    const auto after = [&](const isph::StepStats& step) {
      s = step;
      const bool frame = clock.due(sim.time()), probe = probes && probe_clock.due(sim.time());
      if ((frame && gather_frames) || probe) view.gather();
      if (frame) write_frame();
      if (outputs) {
        outputs->step(s);
      } else {
        if (frame) ++clock.next_frame;
        if (probe) probe_clock.advance(sim.time());
      }
      progress.update(s);
      if ((stopped = stop_requested(sim))) return isph::Continue::Stop;
      const auto now = std::chrono::steady_clock::now();
      bool due = every.every_steps > 0 && sim.steps() % every.every_steps == 0;
      if (every.every_minutes > 0) { // rank 0's clock decides for all
        const bool late = root && std::chrono::duration<double>(now - last_checkpoint).count() >=
                                      60.0 * every.every_minutes;
        due = due || (sim.ranks() ? sim.ranks()->any(late) : late);
      }
      if (due) {
        write_checkpoint(outputs.get(), sim, ranks);
        last_checkpoint = now;
      }
      return isph::Continue::Yes;
    };
    isph::run_until<D>(sim, cfg.time.end, after, [&] { return clock.next_output(); });
    if (stopped) {
      write_checkpoint(outputs.get(), sim, ranks);
      progress.done();
      if (root)
        fmt::print(stderr,
                   "isph: stopped by signal {} at t = {:.6g} s; checkpoint written; continue "
                   "with: {}isph run --restart {}\n",
                   static_cast<int>(stop_signal), sim.time(), ranks > 1 ? "mpirun -np N " : "",
                   out.string());
      return Interrupted;
    }
  } catch (const isph::BlowUp& e) {
    // Every rank throws it at the same step (the health checks are reductions); rank 0 reports.
    progress.done();
    if (!outputs) return BlowUpCode;
    outputs->flush();
    const double ck = outputs->checkpoint_time();
    const std::string restart =
        ck >= 0 || resume
            ? fmt::format("the last checkpoint ({}) is kept: after changing what the diagnosis "
                          "suggests, continue with isph run --restart {} --set key=value",
                          ck >= 0 ? fmt::format("t = {:.6g} s", ck) : "the one restarted from",
                          out.string())
            : std::string("no checkpoint was written (checkpoint.every_steps sets one)");
    write_atomically(out / "blowup.txt", fmt::format("{}\n{}\n", e.what(), restart));
    fmt::print(stderr,
               "isph: run stopped: {}\nisph: the last good frame (t = {:.6g} s) is kept in {}; "
               "{}\n",
               e.what(), outputs->last_frame_time(), out.string(), restart);
    return BlowUpCode;
  }
  progress.update(s, true);
  progress.done();
  progress.removed(s);
  if (outputs) outputs->finish();
  write_checkpoint(outputs.get(), sim, ranks); // a finished run can be taken further: --restart
  if (!outputs) return Ok;
  if (!quiet)
    fmt::print(stderr, "isph: done, {} steps, {} frames, {:.1f} s wall{}\n", sim.steps(),
               outputs->frames(), isph::seconds_since(t0),
               outputs->images().empty() ? "" : "; images in " + outputs->images().string());
  return Ok;
}

} // namespace

int run(const RunOptions& opt) {
  // Under an MPI launcher with several ranks the run is spread over them (docs/parallel.md);
  // alone, MPI starts as a single process (as hypre's AMG needs it anyway).
  isph::start_mpi();
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const auto say = [&](const std::string& text) {
    if (rank == 0) fmt::print(stderr, "isph: {}\n", text);
  };
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  scene::Scene sc;
  auto overrides = opt.overrides;
  if (opt.end_time >= 0) overrides.push_back(fmt::format("time.end={}", opt.end_time));
  const bool restart = !opt.restart.empty();
  const fs::path out = restart           ? opt.restart
                       : opt.out.empty() ? fs::path("runs") / opt.scene.stem()
                                         : opt.out;
  std::string saved, saved_outputs;
  std::unique_ptr<isph::StateReader> resume, resume_outputs;
  int frames = 0;
  try {
    if (restart) { // every rank reads the checkpoint
      const fs::path file = out / "checkpoint.isph";
      saved = isph::read_state_file(file);
      resume = std::make_unique<isph::StateReader>(saved, file.string());
      resume->expect("isph run");
      if (resume->value<int>() != checkpoint_version)
        throw isph::StateError(resume->fmt("written by another version of isph"));
      const std::string scene_file = resume->text(), yaml = resume->text();
      const int threads = resume->value<int>(), saved_ranks = resume->value<int>();
      resume->value(frames);
      saved_outputs = resume->text();
      if (rank == 0)
        resume_outputs = std::make_unique<isph::StateReader>(saved_outputs, file.string());
      // One rank gives the same bits on any thread count (docs/usage.md); a partition does not.
      if ((saved_ranks > 1 || ranks > 1) && !opt.quiet)
        say(fmt::format("warning: the checkpoint was written on {} rank(s) x {} threads, this run "
                        "has {} x {}: it goes on, but not bit for bit as the run would have (over "
                        "several ranks a restart partitions the particles anew)",
                        saved_ranks, threads, ranks, omp_get_max_threads()));
      sc = scene::parse_scene(yaml, scene_file, overrides);
      sc.file = scene_file;
    } else {
      sc = scene::load_scene(opt.scene, overrides);
    }
  } catch (const scene::SceneError& e) {
    say(e.what());
    return InputError;
  } catch (const isph::StateError& e) {
    say(fmt::format("cannot restart: {}", e.what()));
    return InputError;
  }
  try {
    const Resume from{resume.get(), resume_outputs.get(), frames};
    return sc.config.dim == 2 ? run_dim<2>(sc, out, opt.quiet, from, MPI_COMM_WORLD, rank, ranks)
                              : run_dim<3>(sc, out, opt.quiet, from, MPI_COMM_WORLD, rank, ranks);
  } catch (const scene::SceneError& e) {
    say(e.what());
    return InputError;
  } catch (const isph::ConfigError& e) { // the same on every rank (one scene, reductions)
    say(fmt::format("{}: {}", sc.file.string(), e.what()));
    return InputError;
  } catch (const isph::StateError& e) {
    say(fmt::format("cannot restart: {}", e.what()));
    return InputError;
  } catch (const std::exception& e) {
    // Over several ranks a failure of one rank alone (a file it cannot write, memory) would leave
    // the others waiting in the next exchange: it takes the whole run down.
    fmt::print(stderr, "isph: {}{}\n", ranks > 1 ? fmt::format("rank {}: ", rank) : "", e.what());
    if (ranks > 1) MPI_Abort(MPI_COMM_WORLD, RuntimeFailure);
    return RuntimeFailure;
  }
}

} // namespace app
