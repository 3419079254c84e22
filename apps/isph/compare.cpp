#include "compare.hpp"
#include "isph/core/types.hpp"
#include "legend.hpp"
#include "metrics.hpp"
#include "plot.hpp"
#include "render_run.hpp"
#include "renderer.hpp"
#include "run.hpp"
#include "scene.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fstream>

namespace comparison {

namespace fs = std::filesystem;

namespace {

struct Run {
  std::string design;
  double dx = 0.0;
  int dim = 2;
  fs::path dir;
  std::vector<double> summary;                ///< metric_names() order
  std::vector<std::vector<double>> over_time; ///< rows of metrics.csv: time, metrics...
};

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// metrics.csv or metrics_summary.csv of a run; an unreadable file is the input's fault.
std::vector<std::vector<double>> read_csv(const fs::path& file) {
  try {
    return app::read_metrics(file);
  } catch (const std::runtime_error& e) {
    throw Failure(e.what());
  }
}

void load_metrics(Run& r) {
  const auto summary = read_csv(r.dir / "metrics_summary.csv");
  if (summary.size() != 1 || summary[0].size() != app::metric_names().size())
    throw Failure(fmt::format("{}: expected one row of {} metrics", r.dir.string(),
                              app::metric_names().size()));
  r.summary = summary[0];
  r.over_time = read_csv(r.dir / "metrics.csv");
}

/// The runs of every input at every resolution, running the scenes that have no finished run.
std::vector<Run> gather(const CompareOptions& opt) {
  std::vector<Run> runs;
  // Designs of one dimension only: refused before any scene runs.
  const auto check_dimension = [&](const Run& r) {
    if (!runs.empty() && r.dim != runs.front().dim)
      throw Failure(fmt::format("{} is {}D and {} is {}D: compare designs of one dimension",
                                runs.front().dir.string(), runs.front().dim, r.dir.string(),
                                r.dim));
  };
  for (const auto& in : opt.inputs) {
    if (fs::is_directory(in)) {
      if (!fs::exists(in / "metrics_summary.csv"))
        throw Failure(fmt::format("{}: not a finished run with metrics (no metrics_summary.csv; "
                                  "the scene needs a structure body and must run to its end)",
                                  in.string()));
      Run r{in.filename().string(), 0.0, 2, in, {}, {}};
      const isph::FrameData first = isph::read_frame(in / "particles.h5", 0);
      r.dx = render::run_dx(in, first);
      r.dim = render::frame_view(first).three_d ? 3 : 2;
      check_dimension(r);
      runs.push_back(std::move(r));
      continue;
    }
    if (!fs::is_regular_file(in))
      throw Failure(fmt::format("{}: neither a scene file nor a run directory", in.string()));
    const auto scene = scene::load_scene(in);
    const std::vector<double> resolutions =
        opt.dx.empty() ? std::vector<double>{scene.config.dx} : opt.dx;
    for (const double dx : resolutions) {
      Run r{in.stem().string(),
            dx,
            scene.config.dim,
            opt.out / fmt::format("dx_{:g}", dx) / in.stem(),
            {},
            {}};
      check_dimension(r);
      if (!fs::exists(r.dir / "metrics_summary.csv")) {
        fmt::print(stderr, "isph compare: running {} at dx = {:g} m -> {}\n", in.string(), dx,
                   r.dir.string());
        app::RunOptions ro;
        ro.scene = in;
        ro.out = r.dir;
        ro.overrides = {fmt::format("dx={}", dx), "render.enabled=false"};
        ro.end_time = opt.end_time;
        ro.threads = opt.threads;
        ro.quiet = true;
        if (const int rc = app::run(ro); rc != 0)
          throw Failure(fmt::format("the run of {} at dx = {:g} m failed (exit code {}; see "
                                    "{}/blowup.txt if it blew up)",
                                    in.string(), dx, rc, r.dir.string()));
        if (!fs::exists(r.dir / "metrics_summary.csv"))
          throw Failure(
              fmt::format("{}: wrote no metrics (the scene has no structure body)", in.string()));
      }
      runs.push_back(std::move(r));
    }
  }
  for (auto& r : runs)
    load_metrics(r);
  return runs;
}

/// The designs at resolution dx ordered by scour area (then depth), least first.
std::vector<const Run*> ranking(const std::vector<Run>& runs, double dx) {
  std::vector<const Run*> at;
  for (const auto& r : runs)
    if (r.dx == dx) at.push_back(&r);
  std::stable_sort(at.begin(), at.end(), [](const Run* a, const Run* b) {
    return std::tie(a->summary[1], a->summary[0]) < std::tie(b->summary[1], b->summary[0]);
  });
  return at;
}

void write_tables(const std::vector<Run>& runs, const std::vector<double>& resolutions,
                  const fs::path& out) {
  const auto& names = app::metric_names();
  std::string csv = fmt::format("design,dx,{}\n", fmt::join(names, ","));
  for (const auto& r : runs)
    csv += fmt::format("{},{:g},{:.6g}\n", r.design, r.dx, fmt::join(r.summary, ","));
  std::ofstream(out / "comparison.csv") << csv;

  std::string md = "# Design comparison\n\nMetrics at the end of each run (DIR/metrics.csv): scour "
                   "depth and area behind the structure, its displacement and rotation, the "
                   "largest water force and pressure on it, the water that went over it (per "
                   "unit width in 2D).\n";
  const auto unit = app::metric_units(runs.front().dim);
  std::vector<std::string> head{"design"};
  for (std::size_t k = 0; k < names.size(); ++k)
    head.push_back(fmt::format("{} [{}]", names[k], unit[k]));
  std::string rule;
  for (std::size_t k = 0; k < head.size(); ++k)
    rule += "---|";
  for (const double dx : resolutions) {
    md += fmt::format("\n## dx = {:g} m\n\n| {} |\n|{}\n", dx, fmt::join(head, " | "), rule);
    for (const Run* r : ranking(runs, dx))
      md += fmt::format("| {} | {:.4g} |\n", r->design, fmt::join(r->summary, " | "));
  }
  md += "\n## Least scour behind the structure\n\n";
  std::vector<std::vector<std::string>> orders;
  for (const double dx : resolutions) {
    std::vector<std::string> order;
    for (const Run* r : ranking(runs, dx))
      order.push_back(r->design);
    md += fmt::format("- dx = {:g} m: {}\n", dx, fmt::join(order, " < "));
    orders.push_back(order);
  }
  const double fine = resolutions.front();
  const auto f = ranking(runs, fine);
  if (resolutions.size() < 2) {
    md += "\nOne resolution only: run with two `--dx` values to check the ranking.\n";
  } else if (f.size() < 2) {
    md += "\nFewer than two designs at the finest resolution: nothing to rank.\n";
  } else {
    const bool same = std::all_of(orders.begin(), orders.end(),
                                  [&](const auto& o) { return o == orders.front(); });
    const bool best = std::all_of(orders.begin(), orders.end(), [&](const auto& o) {
      return !o.empty() && o.front() == orders.front().front();
    });
    // How sure: the best design's margin over the next at the finest resolution, against how
    // much the scour areas of those two moved between the two finest resolutions (summed).
    const double coarse = resolutions[1];
    const auto c = ranking(runs, coarse);
    double change = 0.0;
    for (const Run* a : {f[0], f[1]})
      for (const Run* b : c)
        if (a->design == b->design) change += std::abs(a->summary[1] - b->summary[1]);
    const double margin = f[1]->summary[1] - f[0]->summary[1];
    md += fmt::format(
        "\n{} At dx = {:g} m {} leads {} by {:.3g} m^2 of scour area; between dx = {:g} and "
        "{:g} m the two designs' scour areas moved by {:.3g} m^2 together, so the lead is {}.\n",
        same   ? "The ranking is the same at every resolution."
        : best ? "The best design is the same at every resolution; the others' order changes."
               : "The ranking changes with the resolution: the best design is not settled.",
        fine, f[0]->design, f[1]->design, margin, coarse, fine, change,
        margin > change ? "larger than that change" : "within that change: not conclusive");
  }
  std::ofstream(out / "comparison.md") << md;
}

/// What each metric is, for the plots' axes (metric_names() order).
const std::vector<std::string>& quantities() {
  static const std::vector<std::string> q{"scour depth behind the structure",
                                          "scour area behind the structure",
                                          "structure displacement",
                                          "structure rotation",
                                          "largest water force on the structure",
                                          "largest water pressure beside the structure",
                                          "overtopping volume"};
  return q;
}

void write_plots(const std::vector<Run>& runs, double dx, const fs::path& out) {
  const auto& names = app::metric_names();
  const auto unit = app::metric_units(runs.front().dim);
  std::size_t designs = 0;
  for (const auto& r : runs)
    designs += r.dx == dx;
  for (std::size_t k = 0; k < names.size(); ++k) {
    plot::Figure f;
    f.title = fmt::format("{}: {} design{}, {}D, dx = {:g} m", quantities()[k], designs,
                          designs == 1 ? "" : "s", runs.front().dim, dx);
    f.x = {"time", "s"};
    f.y = {quantities()[k], unit[k]};
    f.y_from_zero = names[k] != "rotation";
    for (const auto& r : runs) {
      if (r.dx != dx) continue;
      plot::Series s{r.design, {}, {}};
      for (const auto& row : r.over_time)
        if (row.size() > k + 1) {
          s.x.push_back(row[0]);
          s.y.push_back(row[k + 1]);
        }
      f.series.push_back(std::move(s));
    }
    plot::write_figure(f, out / "plots" / names[k]);
  }
}

/// The designs' last frames at resolution dx, one above the other, each labelled.
void write_final_states(const std::vector<Run>& runs, double dx, const fs::path& out) {
  const int w = 1280, h = 320;
  render::Renderer renderer(w, h);
  std::vector<const Run*> at;
  for (const auto& r : runs)
    if (r.dx == dx) at.push_back(&r);
  // Each design's drawing (its first frame, meshes, bed lines) and last frame, read once.
  std::vector<render::RunDrawing> drawings;
  std::vector<isph::FrameData> last;
  for (const Run* r : at) {
    const fs::path h5 = r->dir / "particles.h5";
    drawings.push_back(render::run_drawing(r->dir, 1)); // the bed lines show the scour
    last.push_back(isph::read_frame(h5, static_cast<int>(isph::frame_times(h5).size()) - 1));
  }
  // One frame for all: the flumes of the designs up to the top of their flows at the end.
  const bool three_d = render::frame_view(drawings.front().first).three_d;
  double top = -INFINITY;
  for (const auto& f : last)
    top = std::max(top, render::flow_top(f, three_d));
  const bool walls = render::walls_drawn(-1, three_d);
  render::View view = render::flow_view(drawings.front().first, top, walls);
  for (std::size_t k = 1; k < at.size(); ++k)
    view = render::united(view, render::flow_view(drawings[k].first, top, walls));
  // The panels are four times as wide as high: a lower, more side-on 3D camera fills them.
  view.azimuth_deg = -15.0;
  view.elevation_deg = 18.0;
  render::Style style;
  style.width = w;
  style.height = h;
  style.dx = dx;
  style.walls = walls;
  style.legend = false; // one legend beside the designs
  std::vector<render::Image> images;
  std::vector<std::string> labels;
  std::vector<const isph::FrameData*> shown;
  for (std::size_t k = 0; k < at.size(); ++k) {
    images.push_back(drawings[k].draw(renderer, last[k], view, style));
    labels.push_back(at[k]->design);
    shown.push_back(&last[k]);
  }
  const render::Image legend = render::legend_image(style, render::phases_shown(shown, style), h);
  const render::Image all = render::stack_images(images, labels, &legend);
  render::write_png(out / "final_states.png", all);
}

} // namespace

int compare_designs(const CompareOptions& opt) {
  try {
    if (opt.inputs.empty()) throw Failure("give at least one scene file or run directory");
    fs::create_directories(opt.out);
    const auto runs = gather(opt);
    std::vector<double> resolutions;
    for (const auto& r : runs)
      if (std::find(resolutions.begin(), resolutions.end(), r.dx) == resolutions.end())
        resolutions.push_back(r.dx);
    std::sort(resolutions.begin(), resolutions.end()); // finest first
    write_tables(runs, resolutions, opt.out);
    write_plots(runs, resolutions.front(), opt.out);
    write_final_states(runs, resolutions.front(), opt.out);
    fmt::print(stderr,
               "isph compare: {} runs -> {}/comparison.md, comparison.csv, plots/, "
               "final_states.png\n",
               runs.size(), opt.out.string());
    return app::Ok;
  } catch (const Failure& e) {
    fmt::print(stderr, "isph compare: {}\n", e.what());
    return app::InputError;
  } catch (const scene::SceneError& e) {
    fmt::print(stderr, "isph compare: {}\n", e.what());
    return app::InputError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "isph compare: {}\n", e.what());
    return app::RuntimeFailure;
  }
}

} // namespace comparison
