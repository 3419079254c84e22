#pragma once
/// \file compare.hpp
/// The `isph compare` verb: several designs (scenes, run at one or more resolutions, or finished
/// run directories) side by side: which leaves the least scour behind the structure, and whether
/// that ranking holds when the resolution changes.
#include <filesystem>
#include <string>
#include <vector>

namespace comparison {

struct CompareOptions {
  std::vector<std::filesystem::path> inputs; ///< scene files (.yaml) or run directories
  std::filesystem::path out = "compare";
  std::vector<double> dx; ///< resolutions the scenes run at; empty: each scene's own dx
  double end_time = -1.0; ///< < 0: each scene's time.end
  int threads = 0;
};

/// Runs the scenes that have no finished run under OUT/dx_<dx>/<scene name> (a run is finished
/// when its metrics_summary.csv exists), then writes OUT/comparison.csv and comparison.md (the
/// metrics of every design at every resolution, the ranking by scour area at each, and whether it
/// holds), OUT/plots/<metric>.png, .svg and .gp (each metric over time, finest resolution) and
/// OUT/final_states.png (the designs' last frames, one above the other). Returns a process exit
/// code after printing any error to stderr.
int compare_designs(const CompareOptions& opt);

} // namespace comparison
