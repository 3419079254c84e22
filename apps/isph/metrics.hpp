#pragma once
/// \file metrics.hpp
/// What a design is judged by (`DIR/metrics.csv`, one row per output frame, and
/// `DIR/metrics_summary.csv`, one row at the end): the scour behind the structure (the soil
/// lost from each column since t = 0, isph::soil_loss), the structure's displacement and rotation,
/// the largest water force and pressure on it, and the water that went over it; and, after those,
/// where every moving body (a paddle, a free structure) is at each frame. Measurements of the
/// particle store and the simulation's bodies; no physics.
#include "isph/core/state_archive.hpp"
#include "isph/io/output.hpp"
#include "isph/io/profiles.hpp"
#include "run_json.hpp"
#include "run_view.hpp"
#include "scene.hpp"
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace app {

/// The summary's columns, in order (also what `isph compare` tabulates).
inline const std::vector<std::string>& metric_names() {
  static const std::vector<std::string> names{"scour_depth",       "scour_area", "displacement",
                                              "rotation",          "max_force",  "max_pressure",
                                              "overtopping_volume"};
  return names;
}

/// The metrics' SI units (metric_names() order): per unit width in 2D (the scour area is the
/// cross-section's in both), the overtopping a volume in 3D.
inline std::vector<std::string> metric_units(int dim) {
  return {"m", "m^2", "m", "rad", dim == 3 ? "N" : "N/m", "Pa", dim == 3 ? "m^3" : "m^2/m"};
}

/// The numeric rows of metrics.csv or metrics_summary.csv, after the header (and the '#' lines
/// that runs from before run.json wrote before it). Throws std::runtime_error naming the file when
/// it cannot be read or a row is not numbers.
std::vector<std::vector<double>> read_metrics(const std::filesystem::path& file);

template <int D>
class MetricsLog {
public:
  /// Off (writes nothing) when the scene has neither a structure body nor a moving one. `sim` at
  /// t = 0; `resume` (else null): a checkpoint's reader at this log's state (what save() wrote).
  MetricsLog(const scene::Scene& sc, const std::filesystem::path& out, RunView<D>& sim,
             isph::StateReader* resume = nullptr);
  void frame(double time);
  /// Writes metrics_summary.csv (the last frame's scour, displacement, rotation and overtopping;
  /// the largest force and pressure over the run).
  void finish();
  /// What metrics.csv and metrics_summary.csv hold, for run.json (metrics_summary.csv only with a
  /// structure).
  void describe(std::vector<CsvDescription>& csvs) const;
  /// metrics.csv's length and the largest force and pressure so far, for a checkpoint.
  void save(isph::StateWriter& w) const;

private:
  /// A body that moves, prescribed or free: metrics.csv's NAME_x, NAME_y (NAME_z) and
  /// NAME_rotation.
  struct MovingBody {
    int body = -1;       ///< its scene body
    std::string name;    ///< its scene name
    int prescribed = -1; ///< its index among the prescribed motions, else -1
    int rigid = -1;      ///< its index among the free bodies, else -1
  };

  bool on() const { return body_ >= 0 || !moving_.empty(); }
  /// The structure's metrics (metric_names() order; empty without a structure).
  std::vector<double> measure();
  /// The moving bodies' centres and rotations at `time`.
  std::vector<double> locate_moving(double time) const;
  /// metrics.csv's columns: the time, the structure's metric_names(), the moving bodies'.
  std::vector<std::string> logged_columns() const;

  RunView<D>* sim_ = nullptr;
  std::filesystem::path dir_;
  int body_ = -1;         ///< the structure's scene body
  std::string structure_; ///< its name
  int rigid_ = -1;        ///< its index among the free bodies, -1 when fixed
  double x_lo_ = 0.0, x_hi_ = 0.0;
  double bins_lo_ = 0.0; ///< where the scour's bins start (bins_origin)
  isph::HeightProfile initial_;
  isph::Vec<D> centre0_;
  double landward0_ = 0.0;
  double max_force_ = 0.0, max_pressure_ = 0.0;
  std::vector<double> last_;
  std::vector<MovingBody> moving_;
  std::unique_ptr<isph::CsvLog> csv_; ///< DIR/metrics.csv; null when off
};

} // namespace app
