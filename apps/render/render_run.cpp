#include "render_run.hpp"
#include "csv_table.hpp"
#include "legend.hpp"
#include "plot.hpp"
#include "scene.hpp"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <limits>

namespace render {

namespace fs = std::filesystem;

namespace {

/// Frame numbers A:B:STEP of n frames.
std::vector<int> select_frames(const std::string& spec, int n) {
  int a = 0, b = n - 1, step = 1;
  if (!spec.empty()) {
    const std::vector<std::string> parts = split(spec, ':');
    if (parts.size() > 3) throw std::invalid_argument("--frames takes A:B:STEP");
    auto number = [&](const std::string& s, int fallback) {
      if (s.empty()) return fallback;
      std::size_t used = 0;
      const int v = std::stoi(s, &used);
      if (used != s.size()) throw std::invalid_argument("--frames: '" + s + "' is not a number");
      return v;
    };
    try {
      a = number(parts[0], 0);
      b = parts.size() > 1 ? number(parts[1], n - 1) : a;
      step = parts.size() > 2 ? number(parts[2], 1) : 1;
    } catch (const std::logic_error& e) {
      throw std::invalid_argument(fmt::format("--frames {}: {}", spec, e.what()));
    }
  }
  if (step < 1 || a < 0 || a >= n || b < a)
    throw std::invalid_argument(fmt::format(
        "--frames {}: the run has frames 0..{}; give A:B:STEP with 0 <= A <= B, STEP >= 1", spec,
        n - 1));
  std::vector<int> out;
  for (int k = a; k <= std::min(b, n - 1); k += step)
    out.push_back(k);
  return out;
}

} // namespace

std::pair<int, int> parse_size(const std::string& s) {
  const auto x = s.find('x');
  try {
    if (x != std::string::npos) {
      std::size_t u1 = 0, u2 = 0;
      const int w = std::stoi(s.substr(0, x), &u1), h = std::stoi(s.substr(x + 1), &u2);
      if (u1 == x && u2 == s.size() - x - 1) return {w, h};
    }
  } catch (const std::logic_error&) {
  }
  throw std::invalid_argument(fmt::format("--size {}: give WIDTHxHEIGHT, e.g. 1280x720", s));
}

double run_dx(const fs::path& run_dir, const isph::FrameData& first) {
  if (const auto dx = scene::scene_dx(run_dir / "scene.yaml")) return *dx;
  const View v = frame_view(first);
  double volume = 1.0;
  const int dims = v.three_d ? 3 : 2;
  for (int a = 0; a < dims; ++a)
    volume *= std::max(v.hi[a] - v.lo[a], 1e-9);
  return std::pow(volume / std::max<std::size_t>(first.x.size(), 1), 1.0 / dims);
}

RunDrawing run_drawing(const fs::path& run_dir, int profiles) {
  RunDrawing d;
  d.first = isph::read_frame(run_dir / "particles.h5", 0);
  d.meshes = read_structure_meshes(run_dir);
  d.dx = run_dx(run_dir, d.first);
  d.profiles = profiles < 0 ? fs::is_directory(run_dir / "profiles") : profiles == 1;
  return d;
}

Image RunDrawing::draw(Renderer& r, const isph::FrameData& f, const View& view,
                       const Style& style) const {
  std::vector<PosedMesh> posed;
  for (const auto& m : meshes)
    posed.push_back({m.body, &m.mesh, body_pose(first, f, m.body, !view.three_d)});
  if (!profiles || view.three_d) return r.draw(f, view, style, posed);
  // Bins of 2 dx: at dx a moving column leaves bins with a particle missing, and notches.
  ProfileOverlay lines;
  const double lo = view.lo[0], hi = view.hi[0];
  lines.surface_and_bed = isph::height_profile(f, lo, hi, 2 * dx, dx);
  lines.initial = isph::height_profile(first, lo, hi, 2 * dx, dx);
  auto& now = lines.surface_and_bed;
  for (std::size_t b = 0; b < now.surface.size(); ++b) // the surface of water, not of a dry bed
    if (now.water[b] == 0) now.surface[b] = std::numeric_limits<double>::quiet_NaN();
  lines.initial.surface.clear();
  // A few spacings: neighbouring bins (2 dx apart) join up to a step of 2.2 dx.
  lines.surface_gap = 3 * dx;
  return r.draw(f, view, style, posed, &lines);
}

namespace {

/// What the camera and the colour bar take from the selected frames of the runs, each frame read
/// once: the top of the flow (flow_top() of up to 16 of each run's frames, spread over the
/// selection, and its last) and the largest value of the field `color` colours by over every
/// selected frame (1 when none is above 0; frames are read for it only with a colour bar).
struct FramesScan {
  double top = -INFINITY;
  double field_max = 0.0;
};
FramesScan scan_frames(const std::vector<fs::path>& h5s,
                       const std::vector<std::vector<int>>& frames, ColorBy color, bool three_d) {
  const bool colour_bar = color != ColorBy::Phase && color != ColorBy::Concentration;
  FramesScan scan;
  for (std::size_t r = 0; r < h5s.size(); ++r) {
    const std::size_t n = frames[r].size(), step = std::max<std::size_t>(1, n / 16);
    for (std::size_t k = 0; k < n; ++k) {
      const bool for_top = k % step == 0 || k == n - 1;
      if (!for_top && !colour_bar) continue;
      const auto f = isph::read_frame(h5s[r], frames[r][k]);
      if (for_top) scan.top = std::max(scan.top, flow_top(f, three_d));
      if (colour_bar)
        for (std::size_t i = 0; i < f.x.size(); ++i)
          if (coloured_by_field(f.phase[i], color))
            scan.field_max = std::max(scan.field_max, field_value(f, i, color));
    }
  }
  if (!(scan.field_max > 0)) scan.field_max = 1.0;
  return scan;
}

/// The frame of `times` nearest to t.
int nearest_frame(const std::vector<double>& times, double t) {
  int best = 0;
  for (int k = 1; k < static_cast<int>(times.size()); ++k)
    if (std::abs(times[k] - t) < std::abs(times[best] - t)) best = k;
  return best;
}

int make_movie(const fs::path& out) {
  if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) {
    fmt::print(stderr, "isph render: --movie needs ffmpeg (apt-get install ffmpeg); the PNG "
                       "frames are written\n");
    return 1;
  }
  const auto cmd =
      fmt::format("ffmpeg -loglevel error -y -framerate 20 -pattern_type glob -i '{}/*_*.png' -c:v "
                  "libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' '{}/movie.mp4'",
                  out.string(), out.string());
  if (std::system(cmd.c_str()) != 0) {
    fmt::print(stderr, "isph render: ffmpeg failed making {}/movie.mp4\n", out.string());
    return 1;
  }
  fmt::print(stderr, "isph render: movie -> {}/movie.mp4\n", out.string());
  return 0;
}

} // namespace

/// probe_<column>.png for every column of the runs' probes.csv (the runs side by side in each
/// plot); returns how many it wrote.
int plot_probes(const std::vector<fs::path>& run_dirs, const fs::path& out) {
  std::vector<Table> tables;
  std::vector<std::string> runs;
  for (const auto& dir : run_dirs) {
    Table t;
    if (!read_table(dir / "probes.csv", t)) continue;
    read_units(dir, "probes.csv", t);
    tables.push_back(std::move(t));
    runs.push_back(fs::absolute(dir).filename().string());
  }
  if (tables.empty()) return 0;
  int plots = 0;
  for (const auto& column : tables[0].names) {
    if (column == "time") continue;
    plot::Figure f;
    f.title = fmt::format("probe {}", column);
    f.x = {"time", "s"};
    f.y = {column, tables[0].unit(column)};
    f.y_from_zero = false;
    for (std::size_t k = 0; k < tables.size(); ++k)
      if (tables[k].column.count(column))
        f.series.push_back({runs[k], tables[k].numbers("time"), tables[k].numbers(column)});
    plot::write_figure(f, out / fmt::format("probe_{}", column));
    ++plots;
  }
  return plots;
}

int render_run(const RenderOptions& opt) {
  Style style;
  std::vector<fs::path> h5s;
  std::vector<std::vector<double>> times;
  std::vector<std::vector<int>> selected;
  std::vector<RunDrawing> runs;
  View view;
  try {
    if (opt.run_dirs.empty()) throw std::invalid_argument("give a run directory");
    style.color = parse_color(opt.color);
    std::tie(style.width, style.height) = parse_size(opt.size);
    for (const auto& dir : opt.run_dirs) {
      h5s.push_back(dir / "particles.h5");
      times.push_back(isph::frame_times(h5s.back()));
    }
    selected.push_back(select_frames(opt.frames, static_cast<int>(times[0].size())));
    for (std::size_t r = 1; r < h5s.size(); ++r) {
      selected.emplace_back();
      for (int k : selected[0])
        selected[r].push_back(nearest_frame(times[r], times[0][k]));
    }
    for (const auto& dir : opt.run_dirs)
      runs.push_back(run_drawing(dir, opt.profiles));
    const bool three_d = frame_view(runs[0].first).three_d;
    style.walls = walls_drawn(opt.walls, three_d);
    style.surfaces = !opt.spheres;
    const FramesScan scan = scan_frames(h5s, selected, style.color, three_d);
    view = flow_view(runs[0].first, scan.top, style.walls);
    for (std::size_t r = 1; r < runs.size(); ++r)
      view = united(view, flow_view(runs[r].first, scan.top, style.walls));
    if (!opt.camera.empty()) apply_camera(view, opt.camera);
    if (style.color == ColorBy::Concentration)
      style.value_max = 1.0;
    else if (style.color != ColorBy::Phase)
      style.value_max = scan.field_max;
  } catch (const std::exception& e) { // bad options, or not a run directory
    fmt::print(stderr, "isph render: {}\n", e.what());
    return 2;
  }
  try {
    const bool montage = runs.size() > 1;
    const fs::path out = !opt.out.empty() ? opt.out
                         : montage        ? fs::path("renders") / "montage"
                                   : fs::path("renders") / fs::absolute(opt.run_dirs[0]).filename();
    fs::create_directories(out);
    style.legend = !montage; // a montage has one legend beside its panels
    Renderer r(style.width, style.height);
    for (std::size_t s = 0; s < selected[0].size(); ++s) {
      std::vector<Image> images;
      std::vector<std::string> labels;
      std::vector<isph::FrameData> frames;
      for (std::size_t k = 0; k < runs.size(); ++k) {
        style.dx = runs[k].dx;
        frames.push_back(isph::read_frame(h5s[k], selected[k][s]));
        images.push_back(runs[k].draw(r, frames.back(), view, style));
        labels.push_back(fs::absolute(opt.run_dirs[k]).filename().string());
      }
      const int frame = selected[0][s];
      if (montage) {
        std::vector<const isph::FrameData*> shown;
        for (const auto& f : frames)
          shown.push_back(&f);
        const Image legend = legend_image(style, phases_shown(shown, style), style.height);
        write_png(out / fmt::format("montage_{:05d}.png", frame),
                  stack_images(images, labels, &legend));
      } else {
        write_png(out / fmt::format("frame_{:05d}.png", frame), images[0]);
      }
    }
    fmt::print(stderr, "isph render: {} {} -> {}\n", selected[0].size(),
               montage ? "montages" : "frames", out.string());
    const int plots = plot_probes(opt.run_dirs, out);
    if (plots > 0) fmt::print(stderr, "isph render: {} probe plots -> {}\n", plots, out.string());
    if (opt.movie) return make_movie(out);
  } catch (const std::exception& e) {
    fmt::print(stderr, "isph render: {}\n", e.what());
    return 1;
  }
  return 0;
}

} // namespace render
