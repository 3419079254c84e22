#pragma once
/// \file run.hpp
/// The `isph run` verb: a scene from file to output directory.
#include <filesystem>
#include <string>
#include <vector>

namespace app {

/// Process exit codes (documented in docs/usage.md).
enum ExitCode : int {
  Ok = 0,
  RuntimeFailure = 1,
  InputError = 2,
  BlowUpCode = 3,
  NeedsRepair = 4, ///< `isph mesh check`: usable only after the repairs that seeding makes
  Interrupted = 5  ///< SIGINT or SIGTERM: a checkpoint was written; `isph run --restart DIR`
};

struct RunOptions {
  std::filesystem::path scene;
  std::filesystem::path out;          ///< empty: runs/<scene name>
  std::filesystem::path restart;      ///< a run directory to continue from its checkpoint
  std::vector<std::string> overrides; ///< --set key.path=value
  double end_time = -1.0;             ///< --end-time, < 0: the scene's
  int threads = 0;                    ///< 0: OpenMP default
  bool quiet = false;
};

/// Runs the scene (or continues the run `restart` from DIR/checkpoint.isph, bit for bit as if it
/// had not stopped) to its end; returns an ExitCode. Errors are printed to stderr.
int run(const RunOptions& opt);

} // namespace app
