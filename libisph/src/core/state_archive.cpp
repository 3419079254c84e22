#include "isph/core/state_archive.hpp"
#include <cstdio>
#include <fcntl.h>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace isph {

namespace {

// The last byte is the layout's version: 2 added the dormant walls (Simulation::save), 3 the
// particles' pressure conditions (a dry wall was 1, now PressureCondition::DryWall) and dropped
// the neighbour lists' rebuild count.
constexpr char magic[8] = {'I', 'S', 'P', 'H', 'S', 'T', 'A', '3'};

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : s)
    h = (h ^ c) * 1099511628211ull;
  return h;
}

} // namespace

void write_state_file(const std::filesystem::path& file, const std::string& payload) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
  const std::uint64_t n = payload.size(), sum = fnv1a(payload);
  bool ok = std::fwrite(magic, 1, sizeof magic, f) == sizeof magic &&
            std::fwrite(&n, sizeof n, 1, f) == 1 && std::fwrite(&sum, sizeof sum, 1, f) == 1 &&
            std::fwrite(payload.data(), 1, n, f) == n;
  // On disk before the rename: otherwise a power cut could leave the new name on empty blocks.
  ok = std::fflush(f) == 0 && ok;
  ok = ::fsync(fileno(f)) == 0 && ok;
  ok = std::fclose(f) == 0 && ok;
  if (!ok) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(fmt::format("cannot write {} (disk full?)", tmp.string()));
  }
  std::filesystem::rename(tmp, file);
}

std::string read_state_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw StateError(fmt::format("{}: cannot open the checkpoint", file.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string all = ss.str();
  constexpr std::size_t head = sizeof magic + 2 * sizeof(std::uint64_t);
  if (all.size() >= head && all.compare(0, sizeof magic - 1, magic, sizeof magic - 1) == 0 &&
      all[sizeof magic - 1] != magic[sizeof magic - 1])
    throw StateError(fmt::format("{}: a checkpoint of another isph version (layout {}, this "
                                 "version reads {}); run the scene from its start",
                                 file.string(), all[sizeof magic - 1], magic[sizeof magic - 1]));
  if (all.size() < head || all.compare(0, sizeof magic, magic, sizeof magic) != 0)
    throw StateError(fmt::format("{}: not an isph checkpoint", file.string()));
  std::uint64_t n, sum;
  std::memcpy(&n, all.data() + sizeof magic, sizeof n);
  std::memcpy(&sum, all.data() + sizeof magic + sizeof n, sizeof sum);
  if (all.size() - head != n)
    throw StateError(
        fmt::format("{}: truncated ({} of {} bytes)", file.string(), all.size() - head, n));
  std::string payload = all.substr(head);
  if (fnv1a(payload) != sum)
    throw StateError(fmt::format("{}: corrupt (checksum mismatch)", file.string()));
  return payload;
}

} // namespace isph
