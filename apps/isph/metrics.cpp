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

/// A free body's rotation from its initial orientation: the signed angle in 2D, the angle about
/// the rotation's axis in 3D.
template <int D>
double rotation_angle(const isph::Mat<D>& M) {
  if constexpr (D == 2)
    return std::atan2(M(1, 0), M(0, 0));
  else
    return std::acos(std::clamp(0.5 * (M.trace() - 1.0), -1.0, 1.0));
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
  const auto& config = sim.config();
  // A scene body's index among the free bodies, -1 if it is not free.
  const auto free_index = [&](int body) {
    const auto it = std::find(config.free_bodies.begin(), config.free_bodies.end(), body);
    return it == config.free_bodies.end() ? -1 : static_cast<int>(it - config.free_bodies.begin());
  };
  for (std::size_t k = 0; k < sc.bodies.size(); ++k) {
    MovingBody m{static_cast<int>(k), sc.bodies[k].name, -1, free_index(static_cast<int>(k))};
    for (std::size_t j = 0; j < config.prescribed.size(); ++j)
      if (config.prescribed[j].body == m.body) m.prescribed = static_cast<int>(j);
    if (m.prescribed >= 0 || m.rigid >= 0) moving_.push_back(std::move(m));
  }
  const auto& mb = sc.metrics;
  for (std::size_t k = 0; k < sc.bodies.size() && body_ < 0; ++k)
    if (sc.bodies[k].kind == scene::Body::Kind::Structure &&
        (mb.structure.empty() || sc.bodies[k].name == mb.structure))
      body_ = static_cast<int>(k);
  if (!on()) return;
  if (body_ >= 0) {
    structure_ = sc.bodies[body_].name;
    rigid_ = free_index(body_);
    const auto& P = sim.particles();
    // The window behind the structure: from its landward face at t = 0 to the domain's end.
    double back = -1e300;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.body[i] == body_) back = std::max(back, P.x[i][0] + 0.5 * config.dx);
    centre0_ = isph::body_centre(P, body_);
    x_lo_ = mb.behind_given ? mb.behind[0] : back;
    x_hi_ = mb.behind_given ? mb.behind[1] : sim.domain().hi[0];
    bins_lo_ = bins_origin(P, x_lo_, x_hi_, config.dx);
    initial_ =
        isph::height_profile(P, bins_lo_, x_hi_, config.dx, config.dx, config.vertical_axis());
    // The water behind the structure at t = 0 (measuring it moves the maxima: restored after).
    const double max_force = max_force_, max_pressure = max_pressure_;
    landward0_ = measure()[6];
    max_force_ = max_force, max_pressure_ = max_pressure;
  }
  if (resume) {
    csv_ = std::make_unique<isph::CsvLog>(out / "metrics.csv", resume_bytes);
    return;
  }
  csv_ = std::make_unique<isph::CsvLog>(out / "metrics.csv",
                                        fmt::format("{}\n", fmt::join(logged_columns(), ",")));
  frame(0.0);
}

template <int D>
void MetricsLog<D>::describe(std::vector<CsvDescription>& csvs) const {
  if (!on()) return;
  std::vector<std::string> units{"s"}, about;
  if (body_ >= 0) {
    about.push_back(fmt::format(
        "structure '{}': the scour and the overtopping over x in [{:.4g}, {:.4g}] m (behind it){}; "
        "the water's pressure force and pressure on it, their largest so far",
        structure_, x_lo_, x_hi_, D == 2 ? ", per metre of width" : ""));
    const auto structure_units = metric_units(D);
    csvs.push_back({"metrics_summary.csv", "at the end of the run: " + about.back(), metric_names(),
                    structure_units});
    units.insert(units.end(), structure_units.begin(), structure_units.end());
  }
  if (!moving_.empty())
    about.push_back(
        "each moving body's centre (the mean of its particles) and its rotation from t = 0 (a "
        "prescribed body's angle about its axis; a free body's signed in 2D, about its rotation's "
        "axis in 3D)");
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    units.insert(units.end(), D, "m");
    units.push_back("rad");
  }
  csvs.push_back({"metrics.csv",
                  fmt::format("one row per output frame: {}", fmt::join(about, "; ")),
                  logged_columns(), units});
}

template <int D>
std::vector<std::string> MetricsLog<D>::logged_columns() const {
  std::vector<std::string> columns{"time"};
  if (body_ >= 0) columns.insert(columns.end(), metric_names().begin(), metric_names().end());
  const char* axis[] = {"x", "y", "z"};
  for (const auto& m : moving_) {
    for (int a = 0; a < D; ++a)
      columns.push_back(m.name + "_" + axis[a]);
    columns.push_back(m.name + "_rotation");
  }
  return columns;
}

template <int D>
std::vector<double> MetricsLog<D>::locate_moving(double time) const {
  std::vector<double> out;
  for (const auto& m : moving_) {
    const isph::Vec<D> centre = isph::body_centre(sim_->particles(), m.body);
    out.insert(out.end(), centre.data(), centre.data() + D);
    out.push_back(m.prescribed >= 0 ? sim_->config().prescribed[m.prescribed].angle.at(time).value
                                    : rotation_angle<D>(sim_->rigid_bodies().rotation(m.rigid)));
  }
  return out;
}

template <int D>
std::vector<double> MetricsLog<D>::measure() {
  if (body_ < 0) return {};
  const auto& P = sim_->particles();
  const double dx = sim_->config().dx;
  const auto change = isph::soil_loss(
      initial_, isph::height_profile(P, bins_lo_, x_hi_, dx, dx, sim_->config().vertical_axis()));
  double displacement = 0.0, rotation = 0.0;
  if (rigid_ >= 0) {
    const auto& R = sim_->rigid_bodies();
    displacement = (R.centre(rigid_) - centre0_).norm();
    rotation = rotation_angle<D>(R.rotation(rigid_));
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
  if (!on()) return;
  last_ = measure();
  std::vector<double> row{time};
  row.insert(row.end(), last_.begin(), last_.end());
  const auto moving = locate_moving(time);
  row.insert(row.end(), moving.begin(), moving.end());
  csv_->row(fmt::format("{:.6g}\n", fmt::join(row, ",")));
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
