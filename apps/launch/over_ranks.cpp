#include "over_ranks.hpp"
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <string_view>
#include <unistd.h>

namespace launch {

bool under_mpiexec() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK");
}

std::vector<std::string> arguments_without_ranks(int argc, const char* const* argv) {
  std::vector<std::string> out;
  for (int k = 1; k < argc; ++k) {
    const std::string_view a = argv[k];
    if (a == "--ranks") {
      ++k; // and its value
      continue;
    }
    if (a.starts_with("--ranks=")) continue;
    out.emplace_back(a);
  }
  return out;
}

int exec_over_ranks(int ranks, const std::vector<std::string>& args) {
  const char* env = std::getenv("ISPH_MPIEXEC");
  const std::string mpiexec = env && *env ? env : ISPH_MPIEXEC_EXECUTABLE;
  // Each rank runs its share on one core: threads beside ranks would share the cores.
  setenv("OMP_NUM_THREADS", "1", 1);
  // Open MPI refuses to start as root unless told (containers and CI run as root).
  if (geteuid() == 0) {
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 0);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 0);
  }
  // This program's own file (a rank that exec'ed /proc/self/exe would run mpiexec's).
  std::error_code ec;
  const std::string self = std::filesystem::read_symlink("/proc/self/exe", ec).string();
  if (ec) {
    fmt::print(stderr, "error: --ranks {}: cannot find this program's file ({})\n", ranks,
               ec.message());
    return 2;
  }
  std::vector<std::string> line{mpiexec, "-n", std::to_string(ranks), "--bind-to", "core", self};
  line.insert(line.end(), args.begin(), args.end());
  std::vector<char*> c_args;
  for (auto& s : line)
    c_args.push_back(s.data());
  c_args.push_back(nullptr);
  std::fflush(stdout);
  execvp(c_args[0], c_args.data());
  fmt::print(stderr,
             "error: --ranks {}: cannot start {} ({}); install Open MPI's mpiexec or set "
             "ISPH_MPIEXEC, or run without --ranks\n",
             ranks, mpiexec, std::strerror(errno));
  return 2;
}

} // namespace launch
