#pragma once
/// \file over_ranks.hpp
/// `--ranks N`: a program runs itself over N MPI ranks (mpiexec), so that a user gets both cores'
/// fast path (hypre's AMG on every rank) without writing the MPI launch.
#include <string>
#include <vector>

namespace launch {

/// Whether this process was started by mpiexec (it is then one rank of the run).
bool under_mpiexec();

/// Replaces this process by `mpiexec -n ranks --bind-to core <this program> args`, each rank on
/// one OpenMP thread; `args` are this program's own arguments without `--ranks`. The mpiexec run is
/// $ISPH_MPIEXEC, else the one found when isph was built. Returns only when it cannot be started:
/// then a message on stderr, and the exit code to give.
int exec_over_ranks(int ranks, const std::vector<std::string>& args);

/// argv[1..] without `--ranks N` (or `--ranks=N`).
std::vector<std::string> arguments_without_ranks(int argc, const char* const* argv);

} // namespace launch
