#include "plot.hpp"
#include "readable_unit.hpp"
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <fstream>
#include <spawn.h>
#include <stdexcept>
#include <sys/wait.h>

extern char** environ;

namespace plot {

namespace fs = std::filesystem;

namespace {

/// Okabe and Ito's colours, told apart with colour-blind vision too; gnuplot's markers, the filled
/// ones first (14 of them: every point type of the cairo terminals but the asterisk).
const char* const colours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                               "#E69F00", "#56B4E9", "#000000", "#999999"};
const int markers[] = {7, 5, 9, 13, 11, 15, 6, 4, 8, 12, 10, 14, 1, 2};
/// At most this many markers a curve (every k-th point beyond), so that dense series stay lines.
constexpr std::size_t kMarkersPerCurve = 60;

/// `text` as a gnuplot single-quoted string (a quote is doubled).
std::string gnuplot_string(const std::string& text) {
  std::string out = "'";
  for (char c : text)
    out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string axis_label(const Axis& a, const ReadableUnit& u) {
  return u.label.empty() ? a.quantity : fmt::format("{} [{}]", a.quantity, u.label);
}

double largest_magnitude(const std::vector<Series>& series, bool of_x) {
  double m = 0.0;
  for (const auto& s : series)
    for (double v : of_x ? s.x : s.y)
      if (std::isfinite(v)) m = std::max(m, std::abs(v));
  return m;
}

/// The curves as gnuplot data blocks ($s0, $s1, ...) in the axes' units; a NaN y is a blank line
/// (gnuplot breaks the line there).
std::string data_blocks(const std::vector<Series>& series, double fx, double fy) {
  std::string out;
  for (std::size_t k = 0; k < series.size(); ++k) {
    out += fmt::format("$s{} << EOD\n", k);
    const auto& s = series[k];
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
      out += std::isfinite(s.x[i]) && std::isfinite(s.y[i])
                 ? fmt::format("{:.9g} {:.9g}\n", s.x[i] * fx, s.y[i] * fy)
                 : "\n";
    out += "EOD\n";
  }
  return out;
}

std::string plot_command(const std::vector<Series>& series) {
  std::string out = "plot ";
  for (std::size_t k = 0; k < series.size(); ++k) {
    const auto& s = series[k];
    const std::size_t every =
        std::max<std::size_t>(1, (s.x.size() + kMarkersPerCurve - 1) / kMarkersPerCurve);
    const CurveStyle look = curve_style(k);
    out += k ? ", \\\n     " : "";
    out += s.markers_only
               ? fmt::format("$s{} using 1:2 with points pt {} ps 0.9 lc rgb '{}' title {}", k,
                             look.marker, look.colour, gnuplot_string(s.name))
               : fmt::format("$s{} using 1:2 with linespoints lw 2 dt {} pt {} ps 0.7 pi {} "
                             "lc rgb '{}' title {}",
                             k, look.dash, look.marker, every, look.colour, gnuplot_string(s.name));
  }
  return out + "\n";
}

bool all(const std::vector<Series>& series, bool (*test)(double)) {
  for (const auto& s : series)
    for (double v : s.y)
      if (std::isfinite(v) && !test(v)) return false;
  return true;
}

bool has_points(const Series& s) {
  for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
    if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) return true;
  return false;
}

std::string script(Figure f, const std::string& name) {
  std::erase_if(f.series, [](const Series& s) { return !has_points(s); });
  const std::string plots = f.series.empty() ? "set label 'no data' at graph 0.5, 0.5 center\n"
                                               "plot [0:1] [0:1] NaN notitle\n"
                                             : plot_command(f.series);
  const ReadableUnit ux = readable_unit(f.x.unit, largest_magnitude(f.series, true));
  const ReadableUnit uy = readable_unit(f.y.unit, largest_magnitude(f.series, false));
  std::string yrange = "[*:*]";
  if (f.y_from_zero && all(f.series, [](double v) { return v <= 0.0; })) yrange = "[*:0]";
  if (f.y_from_zero && all(f.series, [](double v) { return v >= 0.0; })) yrange = "[0:*]";
  const std::string font = "font 'DejaVu Sans,12' noenhanced";
  return fmt::format(
      "# Made by isph with gnuplot; `gnuplot {0}.gp` in this folder makes {0}.png and {0}.svg "
      "anew.\n"
      "# The data are in the axes' units ({1}; {2}).\n"
      "set encoding utf8\n{3}"
      "set title {4}\nset xlabel {5}\nset ylabel {6}\n"
      "set key outside right top vertical Left reverse samplen 2.5 spacing 1.2\n"
      "set grid lt 1 lc rgb '#e6e6e6' lw 1\nset border 3 lc rgb '#444444'\nset tics nomirror\n"
      "set autoscale xfix\nset yrange {7}\nset offsets 0, 0, graph 0.05, 0\n"
      "set terminal pngcairo size {8},{9} {10}\nset output '{0}.png'\n{11}"
      "set terminal svg size {8},{9} dynamic {10}\nset output '{0}.svg'\nreplot\n",
      name, ux.label.empty() ? "dimensionless" : ux.label,
      uy.label.empty() ? "dimensionless" : uy.label, data_blocks(f.series, ux.factor, uy.factor),
      gnuplot_string(f.title), gnuplot_string(axis_label(f.x, ux)),
      gnuplot_string(axis_label(f.y, uy)), yrange, f.width, f.height, font, plots);
}

/// Runs `gnuplot NAME.gp` in `dir`, its messages into NAME.gp.log; std::runtime_error when it
/// cannot start or fails.
void run_gnuplot(const fs::path& dir, const std::string& name) {
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addchdir_np(&io, dir.c_str());
  const std::string log = name + ".gp.log";
  posix_spawn_file_actions_addopen(&io, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::string program = "gnuplot", script_name = name + ".gp";
  char* argv[] = {program.data(), script_name.data(), nullptr};
  pid_t pid = 0;
  const int e = posix_spawnp(&pid, "gnuplot", &io, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&io);
  if (e != 0)
    throw std::runtime_error(fmt::format(
        "cannot run gnuplot ({}): the plots need it (Debian: apt install gnuplot-nox, or "
        "scripts/install-deps.sh)",
        std::strerror(e)));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::ifstream messages(dir / log);
  const std::string text{std::istreambuf_iterator<char>(messages), {}};
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(fmt::format("gnuplot failed on {}: {}", (dir / script_name).string(),
                                         text.empty() ? "no message" : text));
  fs::remove(dir / log);
}

} // namespace

CurveStyle curve_style(std::size_t k) {
  const std::size_t colour = k % std::size(colours), round = k / std::size(colours);
  // Solid, then gnuplot's dashes, dots, dash-dots and dash-dot-dots, then ever longer dashes.
  const std::string dash =
      round < 5 ? std::to_string(round + 1) : fmt::format("({}, 6)", 8 + 4 * (round - 5));
  // Each round moves every colour's marker 3 places along: 3 and 14 share no factor, so a colour
  // meets each of the 14 markers once in 14 rounds.
  return {colours[colour], markers[(colour + 3 * round) % std::size(markers)], dash};
}

void write_figure(const Figure& figure, const fs::path& stem) {
  const fs::path dir = stem.parent_path().empty() ? fs::path(".") : stem.parent_path();
  const std::string name = stem.filename().string();
  fs::create_directories(dir);
  {
    std::ofstream gp(dir / (name + ".gp"));
    gp << script(figure, name);
    if (!gp)
      throw std::runtime_error(fmt::format("cannot write {}", (dir / (name + ".gp")).string()));
  }
  run_gnuplot(dir, name);
}

} // namespace plot
