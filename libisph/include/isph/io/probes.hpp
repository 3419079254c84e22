#pragma once
/// \file probes.hpp
/// Probes of a run (the `probes:` block of a scene), as the experiments measure: pressure sensors
/// on walls and structures averaged over the sensor's face, velocity points, wave gauges, and the
/// water's force and moment on a body or a section of wall. One row of values per call.
#include "isph/core/config.hpp"
#include "isph/core/setting.hpp"
#include "isph/core/sph.hpp"
#include "isph/io/pressure_history.hpp"
#include <array>
#include <string>
#include <vector>

namespace isph {

/// A pressure sensor: the pressure at `at` (a point of the wall's surface), averaged over the
/// sensor's face of diameter `size` (a segment in 2D, a disc in 3D) across the unit wall normal
/// `normal` (required when size > 0).
struct PressureProbe {
  std::string name;
  std::array<double, 3> at{}, normal{};
  double size = 0.0; ///< [m]; 0: a point
};

/// The fluid's velocity at a point.
struct VelocityProbe {
  std::string name;
  std::array<double, 3> at{};
};

/// The free-surface elevation along the vertical line through `at` (its vertical coordinate is
/// not read).
struct WaveGauge {
  std::string name;
  std::array<double, 3> at{};
};

/// The run-up: the highest the water reaches on the walls and structures within the box [lo, hi]
/// (a beach's slope, the face of a wall).
struct RunupProbe {
  std::string name;
  std::array<double, 3> lo{}, hi{};
};

/// Where a body is: the centre of scene body `body`'s particles (a paddle, a free structure).
struct BodyProbe {
  std::string name;
  int body = -1;
};

/// The water's pressure force on the boundary particles of scene body `body` (a structure, fixed
/// or free, or a wall) and its moment about `about`; with a region, only those within the box
/// [lo, hi] (a section of wall).
struct LoadProbe {
  std::string name;
  int body = -1;
  bool region = false;
  std::array<double, 3> lo{}, hi{}, about{};
};

struct ProbeSettings {
  double interval = 0.0; ///< [s] between rows; 0: every step
  /// [s] the pressure sensors' response time, over which their `_mean` columns average
  /// (PressureHistory); 0: the row's own pressure
  double response_time = 1e-3;
  std::vector<PressureProbe> pressure;
  std::vector<VelocityProbe> velocity;
  std::vector<WaveGauge> gauges;
  std::vector<RunupProbe> runup;
  std::vector<BodyProbe> bodies;
  std::vector<LoadProbe> loads;
  bool empty() const {
    return pressure.empty() && velocity.empty() && gauges.empty() && runup.empty() &&
           bodies.empty() && loads.empty();
  }
};

/// The probes' scalar settings (probes.interval, probes.response_time), declared once
/// (setting.hpp).
const std::vector<Setting<ProbeSettings>>& probe_settings();

/// Checks the settings' bounds and every probe (names unique and CSV-safe, points inside the
/// domain, sizes not negative, normals of unit length where a size is given, bodies among the
/// scene's `bodies` ones, regions and run-up boxes with lo < hi); ConfigError with the key
/// (probes.pressure.0.size, ...) otherwise.
void validate(const ProbeSettings& s, const SimulationConfig& c, int bodies);

/// The probes' values at the state of a context, in the order of columns().
///
/// Interpolation (pressure, velocity): first-order moving least squares over the fluid particles
/// within the kernel's support of the point, f(x) = a with (a, b) minimising
/// sum_j V_j W(x - x_j) (f_j - a - b . (x_j - x))^2, exact for linear fields (the hydrostatic
/// pressure, also at a wall's surface where the fluid lies on one side only); Shepard's mean
/// sum_j V_j W f_j / sum_j V_j W where too few neighbours span the space. A sensor with no fluid
/// within the support reads p = 0 (dry) and NaN velocity. A sensor's face is sampled at 5 points
/// (2D) or 21 points of a 5 x 5 grid within the disc (3D), and the pressure averaged over them.
///
/// Gauge: the highest fluid particle within dx of the vertical line whose kernel sum is at
/// least half the full support's (spray and lone drops are left out), plus dx / 2 (the top of its
/// cell: a still surface seeded on the lattice reads its height exactly); NaN where there is none.
///
/// Run-up: the top of the cell (+ dx / 2, as the gauge) of the highest fluid particle within
/// the box that lies on a wall or structure (a boundary particle within 1.5 dx) with at least two
/// fluid particles within 1.5 dx: the water's edge on the solid, not spray above it nor a lone
/// particle or pair left on the wall. A still surface reads its level; on a slope the edge lies
/// within dx of the value. NaN where the box holds no such particle.
///
/// Bodies: the mean position of the body's particles (its centre; a moving wall's, a free
/// structure's).
///
/// Loads: the sum of water_load() over the body's (or region's) particles, and the moment
/// sum (x_i - about) x f_i (2D: its z component).
template <int D>
class Probes {
public:
  /// dx and the vertical axis (the gauges') from the run's configuration.
  Probes(const ProbeSettings& s, const SimulationConfig& c)
      : s_(s), dx_(c.dx), up_(c.vertical_axis()) {}
  /// The column names: name for a pressure [Pa], gauge [m] or run-up [m]; name_x, name_y
  /// (name_z) for a velocity [m/s] or a body's centre [m]; name_fx ... and name_m (2D) or
  /// name_mx ... (3D) for a load [N, N m; per m in 2D].
  std::vector<std::string> columns() const;
  /// The SI unit of each column, in the order of columns() ("Pa", "m/s", "m", "N", "N m"; in 2D
  /// per metre of width: "N/m", "N m/m").
  std::vector<std::string> units() const;
  std::vector<double> measure(const SphContext<D>& c) const;

private:
  ProbeSettings s_;
  double dx_;
  int up_;
};

/// The probes' rows in time: at each row the probes' values (Probes), each pressure sensor's
/// followed by its mean over probes.response_time and its impulse since the first row
/// (PressureHistory, from the rows' pressures: probes.interval is its sampling).
template <int D>
class ProbeSeries {
public:
  ProbeSeries(const ProbeSettings& s, const SimulationConfig& c)
      : probes_(s, c), pressures_(s.pressure.size()), history_(s.pressure.size(), s.response_time) {
  }
  /// Probes::columns(), with name_mean [Pa] and name_impulse [Pa s] after each pressure name.
  std::vector<std::string> columns() const;
  std::vector<std::string> units() const;
  /// The row at time t (after the last row's), in the order of columns().
  std::vector<double> row(double t, const SphContext<D>& c);

  void save(StateWriter& w) const { history_.save(w); }
  void restore(StateReader& r) { history_.restore(r); }

private:
  Probes<D> probes_;
  std::size_t pressures_;
  PressureHistory history_;
};

} // namespace isph
