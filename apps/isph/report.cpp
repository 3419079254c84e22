#include "report.hpp"
#include "csv_table.hpp"
#include "plot.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace report {

namespace fs = std::filesystem;

namespace {

using render::read_table;
using render::Table;

/// Draws a validation figure into OUT/validation/NAME.png, .svg and .gp; returns the PNG's path
/// relative to OUT, as the report links it.
std::string figure(const fs::path& out, const std::string& name, plot::Figure f) {
  plot::write_figure(f, out / "validation" / name);
  return fmt::format("validation/{}.png", name);
}

/// One section of the report: its Markdown and whether its CSVs were found.
struct Section {
  std::string markdown;
  bool found = false;
};

/// Velocity profiles u(y) against the exact one: the largest error relative to the peak.
Section profile_case(const fs::path& dir, const fs::path& out, const std::string& stem,
                     const std::string& title) {
  Section s;
  Table t;
  if (!read_table(dir / (stem + ".csv"), t)) return s;
  s.found = true;
  const auto y = t.numbers("y"), sim = t.numbers("u_sim"), exact = t.numbers("u_exact");
  double peak = 0.0, worst = 0.0, sq = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    peak = std::max(peak, std::abs(exact[i]));
    worst = std::max(worst, std::abs(sim[i] - exact[i]));
    sq += (sim[i] - exact[i]) * (sim[i] - exact[i]);
  }
  const double rms = y.empty() ? 0.0 : std::sqrt(sq / double(y.size()));
  // Sorted by y, one point per particle row.
  std::vector<std::size_t> order(y.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return y[a] < y[b]; });
  plot::Series a{"simulation", {}, {}}, b{"exact", {}, {}};
  for (auto i : order) {
    a.x.push_back(y[i]), a.y.push_back(sim[i]);
    b.x.push_back(y[i]), b.y.push_back(exact[i]);
  }
  const auto png = figure(out, stem, {title, {"y", "m"}, {"velocity u", "m/s"}, {b, a}});
  s.markdown =
      fmt::format("### {}\n\n{}\n\nLargest error {:.2f} % of the peak velocity, rms {:.2f} "
                  "%.\n\n![{}]({})\n\n",
                  title, t.comment, 100 * worst / peak, 100 * rms / peak, title, png);
  return s;
}

/// The dry dam break against Martin & Moyce (1952): front Z(T) and residual height H(tau).
Section dam_break_case(const fs::path& dir, const fs::path& out) {
  Section s;
  Table curve, points;
  if (!read_table(dir / "dam_break_measured.csv", curve) ||
      !read_table(dir / "dam_break_vs_martin_moyce.csv", points))
    return s;
  s.found = true;
  s.markdown =
      fmt::format("### Dry dam break against Martin & Moyce (1952)\n\n{}; the experiment "
                  "from Martin & Moyce (1952), Phil. Trans. R. Soc. Lond. A 244:312-324, Tables 2 "
                  "and 6 (`tests/reference/martin_moyce_1952_*.csv`).\n\n",
                  curve.comment);
  const auto& quantity = points.text("quantity");
  const auto at = points.numbers("T_or_tau"), exp = points.numbers("experiment"),
             sim = points.numbers("simulation"), err = points.numbers("error");
  for (const auto& [name, x, y, label, q] :
       {std::tuple{"front", "T", "Z", "front x/a against t sqrt(2g/a)", "front"},
        {"height", "tau", "H", "column height h/2a against t sqrt(g/a)", "height"}}) {
    plot::Series a{"simulation", {}, {}}, b{"experiment (Martin & Moyce 1952)", {}, {}, true};
    std::string rows =
        fmt::format("| {} | experiment | simulation | error |\n|---|---|---|---|\n", x);
    double worst = 0.0;
    for (std::size_t k = 0; k < quantity.size(); ++k) {
      if (quantity[k] != q) continue;
      b.x.push_back(at[k]);
      b.y.push_back(exp[k]);
      worst = std::max(worst, std::abs(err[k]));
      rows += fmt::format("| {:g} | {:g} | {:.3f} | {:+.1f} % |\n", at[k], exp[k], sim[k],
                          100 * err[k]);
    }
    // The simulated curve over the experiment's span (the run goes on to the tank's end).
    const double last = b.x.empty() ? INFINITY : 1.1 * *std::max_element(b.x.begin(), b.x.end());
    const auto cx = curve.numbers(x), cy = curve.numbers(y);
    for (std::size_t k = 0; k < cx.size(); ++k)
      if (cx[k] <= last) a.x.push_back(cx[k]), a.y.push_back(cy[k]);
    const bool front = name == std::string("front");
    const auto png =
        figure(out, fmt::format("dam_break_{}", name),
               {front ? "Dry dam break: surge front" : "Dry dam break: residual column height",
                {front ? "t sqrt(2g/a)" : "t sqrt(g/a)", ""},
                {front ? "front x/a" : "height h/2a", ""},
                {b, a}});
    s.markdown += fmt::format("#### {}\n\n![{}]({})\n\nLargest relative error {:.1f} %.\n\n{}\n",
                              label, label, png, 100 * worst, rows);
  }
  // One run's front speed depends on its sequence of steps: the test runs at three cfl numbers
  // and asserts their mean (front_speed); the runs' own are front_speed_at_cfl.
  std::string runs;
  for (std::size_t k = 0; k < quantity.size(); ++k)
    if (quantity[k] == "front_speed_at_cfl")
      runs += fmt::format("{}cfl {:.2f}: {:.3f} ({:+.1f} %)", runs.empty() ? "" : "; ", at[k],
                          sim[k], 100 * err[k]);
  for (std::size_t k = 0; k < quantity.size(); ++k)
    if (quantity[k] == "front_speed")
      s.markdown +=
          fmt::format("Front speed over 1.5 <= T <= 3.3: experiment {:.3f}, simulation {:.3f} "
                      "({:+.1f} %){}.\n\n",
                      exp[k], sim[k], 100 * err[k],
                      runs.empty() ? "" : fmt::format(", the mean of the runs at {}", runs));
  return s;
}

/// The scalar checks (check_<name>.csv): one table of every quantity against its reference.
Section scalar_checks(const fs::path& dir) {
  Section s;
  std::vector<fs::path> files;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir)) {
      const auto name = e.path().filename().string();
      if (name.rfind("check_", 0) == 0 && e.path().extension() == ".csv") files.push_back(e.path());
    }
  std::sort(files.begin(), files.end());
  if (files.empty()) return s;
  s.found = true;
  s.markdown = "### Exact and published values\n\n| case | quantity | reference | measured | "
               "error |\n|---|---|---|---|---|\n";
  for (const auto& f : files) {
    Table t;
    if (!read_table(f, t)) continue;
    const auto& q = t.text("quantity");
    const auto ref = t.numbers("reference"), got = t.numbers("measured"), err = t.numbers("error");
    for (std::size_t k = 0; k < q.size(); ++k)
      s.markdown += fmt::format("| {} | {} | {:.6g} | {:.6g} | {:+.2f} % |\n", t.comment, q[k],
                                ref[k], got[k], 100 * err[k]);
  }
  s.markdown += "\n";
  return s;
}

/// The Louvain runs (ctest -L validation): front and eroded area over time; no digitized measured
/// profile of Fraccarollo & Capart (2002) was found in public sources, so the two runs (with and
/// without the suspension layers) are drawn against each other.
Section louvain_case(const fs::path& dir, const fs::path& out) {
  Section s;
  std::vector<plot::Series> front, eroded;
  std::string about;
  for (const auto* stem : {"louvain_2d_suspension", "louvain_2d_no_suspension"}) {
    Table t;
    if (!read_table(dir / (std::string(stem) + ".csv"), t)) continue;
    if (!about.empty()) about.append("; ");
    about.append(t.comment);
    front.push_back({stem + 11, t.numbers("time"), t.numbers("front_x")});
    eroded.push_back({stem + 11, t.numbers("time"), t.numbers("eroded_area")});
  }
  if (front.empty()) return s;
  s.found = true;
  figure(out, "louvain_front",
         {"Louvain erosional dam break: wave front", {"time", "s"}, {"front x", "m"}, front});
  figure(out, "louvain_eroded",
         {"Louvain erosional dam break: eroded area",
          {"time", "s"},
          {"eroded area", "m^2/m"},
          eroded});
  s.markdown = fmt::format(
      "### Louvain erosional dam break (Fraccarollo & Capart 2002)\n\n{}. No digitized "
      "measured profiles were found in public sources (the seed paper compares with the "
      "experiment's photographs): the runs are shown, not "
      "scored.\n\n![front](validation/louvain_front.png)\n![eroded](validation/louvain_eroded.png)"
      "\n\n",
      about);
  return s;
}

/// The 3D dam break of Lobovsky et al. (2014) (ctest -L validation): each sensor's smoothed
/// pressure against the experiment's.
Section lobovsky_case(const fs::path& dir, const fs::path& out) {
  Section s;
  for (const char* sensor : {"p1", "p3", "p4"}) {
    Table sim, exp;
    if (!read_table(dir / fmt::format("lobovsky_{}.csv", sensor), sim) ||
        !read_table(dir / fmt::format("lobovsky_{}_experiment.csv", sensor), exp))
      continue;
    if (!s.found)
      s.markdown = fmt::format("### 3D dam break against Lobovsky et al. (2014)\n\n{}; {}. The "
                               "simulated pressure is the sensor's, averaged over 2.5 ms.\n\n",
                               sim.comment, exp.comment);
    s.found = true;
    const auto png = figure(out, fmt::format("lobovsky_{}", sensor),
                            {fmt::format("3D dam break (Lobovsky et al. 2014), sensor {}", sensor),
                             {"t sqrt(g/H)", ""},
                             {"p/(rho g H)", ""},
                             {{"experiment", exp.numbers("t_star"), exp.numbers("p_star")},
                              {"ISPH", sim.numbers("t_star"), sim.numbers("p_star_smoothed")}},
                             false});
    s.markdown += fmt::format("![{}]({})\n", sensor, png);
  }
  if (s.found) s.markdown += "\n";
  return s;
}

} // namespace

int validation_report(const ReportOptions& opt) {
  // The velocity-profile cases: the CSV's stem and the section's title.
  const std::vector<std::pair<std::string, std::string>> profiles{
      {"poiseuille_quintic_h1_explicit", "Newtonian plane Poiseuille, quintic kernel"},
      {"poiseuille_quintic_h1_implicit", "Newtonian plane Poiseuille, implicit viscosity"},
      {"poiseuille_wendland_h2_explicit", "Newtonian plane Poiseuille, Wendland kernel"},
      {"bingham_poiseuille_Bn0.2", "Bingham plane Poiseuille, Bn = 0.2"},
      {"bingham_poiseuille_Bn0.5", "Bingham plane Poiseuille, Bn = 0.5"}};
  bool any = fs::exists(opt.results / "dam_break_measured.csv") ||
             fs::exists(opt.results / "louvain_2d_suspension.csv");
  if (fs::is_directory(opt.results))
    for (const auto& e : fs::directory_iterator(opt.results))
      any = any || e.path().filename().string().rfind("check_", 0) == 0;
  for (const auto& p : profiles)
    any = any || fs::exists(opt.results / (p.first + ".csv"));
  if (!any) { // before anything is written
    fmt::print(stderr,
               "isph report: {} holds none of the validation CSVs (run `ctest -L validation` "
               "first)\n",
               opt.results.string());
    return 2;
  }
  try {
    fs::create_directories(opt.out / "validation");
    std::vector<std::pair<std::string, Section>> sections;
    sections.emplace_back("exact and published values (check_*.csv)", scalar_checks(opt.results));
    sections.emplace_back("dry dam break (ctest -L validation)",
                          dam_break_case(opt.results, opt.out));
    sections.emplace_back("Louvain (ctest -L validation)", louvain_case(opt.results, opt.out));
    sections.emplace_back("Lobovsky 3D dam break (ctest -L validation)",
                          lobovsky_case(opt.results, opt.out));
    for (const auto& [stem, title] : profiles)
      sections.emplace_back(stem, profile_case(opt.results, opt.out, stem, title));
    std::string md = fmt::format(
        "# Validation report\n\nGenerated by `isph report {} --out {}` from the CSVs the tests "
        "write (the default suite writes the exact and published values and the Poiseuille "
        "profiles; `ctest -L validation` the dam break, the Louvain runs and the 3D tank). "
        "Regenerate: `ctest --test-dir build -L validation && ./build/apps/isph report "
        "build/tests/validation-results --out docs`.\n\n",
        opt.results.string(), opt.out.string());
    std::string missing;
    for (const auto& [name, s] : sections) {
      if (s.found)
        md += s.markdown;
      else
        missing += fmt::format("- {}: no CSV in {}\n", name, opt.results.string());
    }
    if (!missing.empty()) md += "## Not in this report\n\n" + missing;
    const auto tmp = opt.out / "validation.md.tmp";
    std::ofstream(tmp) << md;
    fs::rename(tmp, opt.out / "validation.md");
    fmt::print(stderr, "isph report: {}\n", (opt.out / "validation.md").string());
  } catch (const std::exception& e) {
    fmt::print(stderr, "isph report: {}\n", e.what());
    return 1;
  }
  return 0;
}

} // namespace report
