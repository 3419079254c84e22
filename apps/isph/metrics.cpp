#include "metrics.hpp"
#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace app {

namespace fs = std::filesystem;

namespace {
/// Where the scour's bins of width dx start, near x_lo: so that the bed's particle columns lie at
/// bins' centres. On a lattice whose columns lie on the bins' edges (the 3D flume at dx = 0.02
/// with the window from x = 1.35 m), a shift of 1e-15 m moved a whole column of soil particles
/// into the next bin, and the soil lost (isph::soil_loss) read a layer of scour where none was.
/// x_lo where the columns are nearer the centres than the edges already.
template <int D>
double bins_origin(const isph::Particles<D>& P, double x_lo, double x_hi, double dx) {
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != isph::Phase::Soil || P.x[i][0] < x_lo || P.x[i][0] >= x_hi) continue;
    const double u = (P.x[i][0] - x_lo) / dx, off = u - std::floor(u) - 0.5; // in [-0.5, 0.5)
    return std::abs(off) > 0.25 ? x_lo + off * dx : x_lo;
  }
  return x_lo;
}
} // namespace

std::vector<std::vector<double>> read_metrics(const fs::path& file) {
  std::ifstream f(file);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot be read", file.string()));
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header = false;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;
      continue;
    }
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    try {
      while (std::getline(cells, cell, ','))
        row.push_back(std::stod(cell));
    } catch (const std::exception&) {
      throw std::runtime_error(fmt::format("{}: malformed row '{}'", file.string(), line));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

template <int D>
MetricsLog<D>::MetricsLog(const scene::Scene& sc, const fs::path& out, RunView<D>& sim,
                          isph::StateReader* resume)
    : sim_(&sim), dir_(out) {
  std::uint64_t resume_bytes = 0;
  if (resume) {
    resume->expect("metrics");
    resume->value(resume_bytes);
    resume->value(max_force_);
    resume->value(max_pressure_);
    resume->array(last_);
  }
  const auto& mb = sc.metrics;
  for (std::size_t k = 0; k < sc.bodies.size() && body_ < 0; ++k)
    if (sc.bodies[k].kind == scene::Body::Kind::Structure &&
        (mb.structure.empty() || sc.bodies[k].name == mb.structure))
      body_ = static_cast<int>(k);
  if (body_ < 0) return;
  structure_ = sc.bodies[body_].name;
  const auto& free = sim.config().free_bodies;
  const auto it = std::find(free.begin(), free.end(), body_);
  if (it != free.end()) rigid_ = static_cast<int>(it - free.begin());
  const auto& P = sim.particles();
  // The window behind the structure: from its landward face at t = 0 to the domain's end.
  double back = -1e300, n = 0;
  centre0_.setZero();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.body[i] == body_) {
      back = std::max(back, P.x[i][0] + 0.5 * sim.config().dx);
      centre0_ += P.x[i];
      ++n;
    }
  centre0_ /= n;
  x_lo_ = mb.behind_given ? mb.behind[0] : back;
  x_hi_ = mb.behind_given ? mb.behind[1] : sim.domain().hi[0];
  bins_lo_ = bins_origin(P, x_lo_, x_hi_, sim.config().dx);
  initial_ = isph::height_profile(P, bins_lo_, x_hi_, sim.config().dx, sim.config().dx,
                                  sim.config().vertical_axis());
  if (resume) {
    const double max_force = max_force_, max_pressure = max_pressure_;
    landward0_ = measure()[6]; // of the initial state (it moves the maxima: restored after)
    max_force_ = max_force, max_pressure_ = max_pressure;
    csv_ = std::make_unique<isph::CsvLog>(out / "metrics.csv", resume_bytes);
    return;
  }
  landward0_ = measure()[6];
  csv_ = std::make_unique<isph::CsvLog>(out / "metrics.csv",
                                        fmt::format("{}\n", fmt::join(logged_columns(), ",")));
  frame(0.0);
}

template <int D>
void MetricsLog<D>::describe(std::vector<CsvDescription>& csvs) const {
  if (body_ < 0) return;
  const std::string about = fmt::format(
      "structure '{}': the scour and the overtopping over x in [{:.4g}, {:.4g}] m (behind it){}; "
      "the water's pressure force and pressure on it, their largest so far",
      structure_, x_lo_, x_hi_, D == 2 ? ", per metre of width" : "");
  auto units = metric_units(D);
  csvs.push_back({"metrics_summary.csv", "at the end of the run: " + about, metric_names(), units});
  units.insert(units.begin(), "s");
  csvs.push_back({"metrics.csv", "one row per output frame: " + about, logged_columns(), units});
}

template <int D>
std::vector<std::string> MetricsLog<D>::logged_columns() {
  auto columns = metric_names();
  columns.insert(columns.begin(), "time");
  return columns;
}

template <int D>
std::vector<double> MetricsLog<D>::measure() {
  const auto& P = sim_->particles();
  const double dx = sim_->config().dx;
  const auto change = isph::soil_loss(
      initial_, isph::height_profile(P, bins_lo_, x_hi_, dx, dx, sim_->config().vertical_axis()));
  double displacement = 0.0, rotation = 0.0;
  if (rigid_ >= 0) {
    const auto& R = sim_->rigid_bodies();
    displacement = (R.centre(rigid_) - centre0_).norm();
    const auto& M = R.rotation(rigid_);
    if constexpr (D == 2)
      rotation = std::atan2(M(1, 0), M(0, 0));
    else
      rotation = std::acos(std::clamp(0.5 * (M.trace() - 1.0), -1.0, 1.0));
  }
  // The water's pressure on the structure: the largest of the water particles within 1.5 dx of it.
  const auto c = sim_->context();
  double pressure = 0.0, landward = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.body[i] == body_)
      c.for_each_pair(i, [&](const isph::Pair<D>& q) {
        if (P.phase[q.j] == isph::Phase::Water && q.r < 1.5 * dx)
          pressure = std::max(pressure, P.p[q.j]);
      });
    if (P.phase[i] == isph::Phase::Water && P.x[i][0] > x_lo_) landward += std::pow(dx, D);
  }
  max_pressure_ = std::max(max_pressure_, pressure);
  max_force_ = std::max(max_force_, sim_->body_force(body_, true).norm());
  return {change.max_depth, change.eroded, displacement,         rotation,
          max_force_,       max_pressure_, landward - landward0_};
}

template <int D>
void MetricsLog<D>::frame(double time) {
  if (body_ < 0) return;
  last_ = measure();
  csv_->row(fmt::format("{:.6g},{:.6g}\n", time, fmt::join(last_, ",")));
  csv_->flush();
}

template <int D>
void MetricsLog<D>::save(isph::StateWriter& w) const {
  w.section("metrics");
  w.value<std::uint64_t>(csv_ ? csv_->bytes() : 0);
  w.value(max_force_);
  w.value(max_pressure_);
  w.array(last_);
}

template <int D>
void MetricsLog<D>::finish() {
  if (body_ < 0) return;
  const fs::path file = dir_ / "metrics_summary.csv", tmp = dir_ / "metrics_summary.csv.tmp";
  {
    std::ofstream f(tmp);
    f << fmt::format("{}\n{:.6g}\n", fmt::join(metric_names(), ","), fmt::join(last_, ","));
  }
  fs::rename(tmp, file);
}

template class MetricsLog<2>;
template class MetricsLog<3>;

} // namespace app
