#pragma once
/// \file output.hpp
/// Run output: the frames (DIR/frames/frame_NNNNN.h5, one HDF5 file each), particles.h5 (their
/// index: a link /frame_NNNNN to each), particles.xmf (XDMF time series for ParaView) and
/// diagnostics.csv (one row per step). Every file stays readable whatever moment the process is
/// killed: a frame, the index and the XDMF are each written aside and renamed into place, the
/// frame first, so that what the index and the XDMF list is whole.
#include "isph/core/particles.hpp"
#include "isph/scheme/step_stats.hpp"
#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <mpi.h>
#include <string>
#include <vector>

namespace isph {

/// A stress tensor in the Voigt order of ParaView's Tensor6 (xx, yy, zz, xy, yz, xz), the layout of
/// the `stress` dataset and of FrameData::stress; the missing components are 0 in 2D.
template <int D>
std::array<double, 6> voigt(const Mat<D>& s) {
  constexpr int row[6] = {0, 1, 2, 0, 1, 0}, col[6] = {0, 1, 2, 1, 2, 2};
  std::array<double, 6> out{};
  for (int k = 0; k < 6; ++k)
    if (row[k] < D && col[k] < D) out[k] = s(row[k], col[k]);
  return out;
}

class FrameWriter {
public:
  /// Creates (truncating; an earlier run's frames go) DIR/particles.h5, with the text attributes
  /// isph_version and isph_revision of the library that wrote it (version.hpp), and
  /// DIR/particles.xmf. With a communicator of several MPI ranks (docs/parallel.md) every rank of
  /// it opens each frame's file through parallel HDF5 (MPI-IO), write() is collective and rank 0
  /// writes the index and the XDMF; MPI_COMM_NULL: one process.
  explicit FrameWriter(const std::filesystem::path& dir, MPI_Comm comm = MPI_COMM_NULL);
  /// Resumes DIR's frames after the first `keep` (a run restarted from a checkpoint): later frames
  /// are deleted, the next write() is frame `keep`. std::runtime_error when one of those frames is
  /// missing or unreadable.
  FrameWriter(const std::filesystem::path& dir, int keep, MPI_Comm comm = MPI_COMM_NULL);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// Appends frame NNNNN (DIR/frames/frame_NNNNN.h5, linked from particles.h5 as /frame_NNNNN,
  /// so read as that group) with datasets position, velocity (N x 3, z = 0 in 2D), pressure,
  /// density, phase, id, body, stress (N x 6: xx, yy, zz, xy, yz, xz; the elastic soil's Cauchy
  /// stress, zero elsewhere), concentration (when given: the soil fraction,
  /// Simulation::soil_concentration()), and attribute `time`. `rows`: how many of p's particles
  /// (the first; all when larger than p) this process writes; over several ranks each rank's
  /// (its owned particles) follow those of the ranks before it.
  template <int D>
  void write(const Particles<D>& p, double time, const std::vector<double>& concentration = {},
             std::size_t rows = static_cast<std::size_t>(-1));

  int frames() const { return static_cast<int>(frames_.size()); }
  /// The time of the last frame written or kept (0 before any).
  double last_time() const { return frames_.empty() ? 0.0 : frames_.back().time; }

private:
  void write_index() const;
  void write_xdmf() const;
  struct Frame {
    double time;
    std::size_t count;
    bool concentration;
  };
  std::filesystem::path dir_;
  MPI_Comm comm_ = MPI_COMM_NULL; ///< several ranks writing the frames, else null
  std::vector<Frame> frames_;
};

/// Whether `name` can head a CSV column as pandas, numpy and gnuplot read it by default: not empty,
/// and no comma, quote, line break or space.
inline bool is_column_name(const std::string& name) {
  return !name.empty() && name.find_first_of(",\"\n\r ") == std::string::npos;
}

/// A CSV log of a run (diagnostics.csv, probes.csv): rows are kept in memory and written whole by
/// flush(), so that a killed run leaves no partial row, and a checkpoint records its length.
class CsvLog {
public:
  /// Creates `file` with `header`, the column names ending in a newline: a CSV's first line is its
  /// header, so that pandas, numpy and spreadsheets read it with their default options (what the
  /// columns mean, their units and the version that wrote them go into the run's run.json).
  CsvLog(const std::filesystem::path& file, const std::string& header);
  /// Resumes `file` after its first `keep_bytes` bytes (what bytes() said at a checkpoint; the rows
  /// written after it are cut off); std::runtime_error when it is missing or shorter.
  CsvLog(const std::filesystem::path& file, std::uint64_t keep_bytes);
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;
  /// Appends a row (ending in a newline) to what the next flush() writes.
  void row(const std::string& line) { pending_ += line; }
  void flush();
  /// The file's length after flush().
  std::uint64_t bytes() const { return bytes_; }

private:
  std::filesystem::path file_;
  std::FILE* f_ = nullptr;
  std::string pending_;
  std::uint64_t bytes_ = 0;
};

/// diagnostics.csv: time, dt, particles, PPE iterations, PPE residual, max |v|, kinetic energy,
/// total mass, wall seconds, the step's time split, the fluid removed, and the PPE systems solved
/// (more than one where the walls' active set changed).
class DiagnosticsLog {
public:
  explicit DiagnosticsLog(const std::filesystem::path& file);
  /// The columns, in the file's order.
  static const std::vector<std::string>& columns();
  /// Each column's SI unit in a run of `dimensions` ("" for counts and ratios; the energy and the
  /// masses per metre of width in 2D).
  static std::vector<std::string> units(int dimensions);
  /// Resumes `file` after its first `keep_bytes` bytes (what bytes() said at a checkpoint).
  DiagnosticsLog(const std::filesystem::path& file, std::uint64_t keep_bytes)
      : log_(file, keep_bytes) {}
  /// Rows are written whole by flush() (at each frame).
  void row(const StepStats& s);
  void flush() { log_.flush(); }
  /// The file's length after flush().
  std::uint64_t bytes() const { return log_.bytes(); }

private:
  CsvLog log_;
};

} // namespace isph
