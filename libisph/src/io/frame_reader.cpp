#include "isph/io/frame_reader.hpp"
#include <algorithm>
#include <fmt/format.h>
#include <hdf5.h>
#include <stdexcept>

namespace isph {

namespace {

/// An HDF5 file opened read-only, closed on scope exit.
struct File {
  hid_t id = -1;
  explicit File(const std::filesystem::path& f) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    if (!std::filesystem::is_regular_file(f))
      throw std::runtime_error(fmt::format("{}: no such file (is this a run directory of "
                                           "`isph run`?)",
                                           f.string()));
    if (H5Fis_hdf5(f.c_str()) <= 0)
      throw std::runtime_error(fmt::format("{}: not an HDF5 file", f.string()));
    // Without HDF5's file lock: a reader needs none, and within the process that wrote the file
    // (isph compare, after its runs) the writer's lock is still seen as held (measured with
    // HDF5 1.10.8: "unable to lock the file", errno 11).
    const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_file_locking(access, false, true);
    id = H5Fopen(f.c_str(), H5F_ACC_RDONLY, access);
    H5Pclose(access);
    if (id < 0) throw std::runtime_error(fmt::format("{}: cannot be opened", f.string()));
  }
  ~File() {
    if (id >= 0) H5Fclose(id);
  }
};

std::string frame_name(int k) {
  return fmt::format("frame_{:05d}", k);
}

/// Reads dataset `name` of `group` as rows x cols values of `type`; rows from the dataset.
template <class T>
std::vector<T> read(hid_t group, const char* name, hid_t type, int cols, const std::string& where) {
  const hid_t set = H5Dopen2(group, name, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error(fmt::format("{}: dataset {} missing", where, name));
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
  H5Sclose(space);
  if (rank < 1 || (cols > 1 && (rank != 2 || dims[1] != hsize_t(cols)))) {
    H5Dclose(set);
    throw std::runtime_error(fmt::format("{}: dataset {} has the wrong shape", where, name));
  }
  std::vector<T> out(dims[0] * cols);
  const herr_t st = H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data());
  H5Dclose(set);
  if (st < 0) throw std::runtime_error(fmt::format("{}: dataset {} unreadable", where, name));
  return out;
}

} // namespace

std::vector<double> frame_times(const std::filesystem::path& file) {
  File f(file);
  std::vector<double> times;
  for (int k = 0;; ++k) {
    const auto name = frame_name(k);
    if (H5Lexists(f.id, name.c_str(), H5P_DEFAULT) <= 0) break;
    const hid_t g = H5Gopen2(f.id, name.c_str(), H5P_DEFAULT);
    double t = 0.0;
    const hid_t a = H5Aopen(g, "time", H5P_DEFAULT);
    const bool ok = a >= 0 && H5Aread(a, H5T_NATIVE_DOUBLE, &t) >= 0;
    if (a >= 0) H5Aclose(a);
    H5Gclose(g);
    if (!ok)
      throw std::runtime_error(fmt::format("{}: {} has no time attribute", file.string(), name));
    times.push_back(t);
  }
  if (times.empty())
    throw std::runtime_error(
        fmt::format("{}: holds no frame (frame_00000 missing)", file.string()));
  return times;
}

FrameData read_frame(const std::filesystem::path& file, int k) {
  File f(file);
  const auto name = frame_name(k);
  const auto where = fmt::format("{}:/{}", file.string(), name);
  if (H5Lexists(f.id, name.c_str(), H5P_DEFAULT) <= 0)
    throw std::runtime_error(fmt::format("{}: no such frame", where));
  const hid_t g = H5Gopen2(f.id, name.c_str(), H5P_DEFAULT);
  FrameData d;
  try {
    const auto x = read<double>(g, "position", H5T_NATIVE_DOUBLE, 3, where);
    const auto v = read<double>(g, "velocity", H5T_NATIVE_DOUBLE, 3, where);
    d.p = read<double>(g, "pressure", H5T_NATIVE_DOUBLE, 1, where);
    d.phase = read<int>(g, "phase", H5T_NATIVE_INT, 1, where);
    const std::size_t n = x.size() / 3;
    auto present = [&](const char* set) { return H5Lexists(g, set, H5P_DEFAULT) > 0; };
    if (present("id")) d.id = read<std::uint32_t>(g, "id", H5T_NATIVE_UINT32, 1, where);
    if (present("body")) d.body = read<std::uint16_t>(g, "body", H5T_NATIVE_UINT16, 1, where);
    if (present("concentration"))
      d.concentration = read<double>(g, "concentration", H5T_NATIVE_DOUBLE, 1, where);
    if (present("stress")) {
      const auto s = read<double>(g, "stress", H5T_NATIVE_DOUBLE, 6, where);
      d.stress.resize(s.size() / 6);
      for (std::size_t i = 0; i < d.stress.size(); ++i)
        std::copy_n(s.begin() + 6 * i, 6, d.stress[i].begin());
    }
    const auto length_ok = [n](std::size_t size) { return size == 0 || size == n; };
    if (v.size() != 3 * n || d.p.size() != n || d.phase.size() != n || !length_ok(d.id.size()) ||
        !length_ok(d.body.size()) || !length_ok(d.concentration.size()) ||
        !length_ok(d.stress.size()))
      throw std::runtime_error(fmt::format("{}: datasets of different lengths", where));
    d.x.resize(n);
    d.v.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) {
        d.x[i][a] = x[3 * i + a];
        d.v[i][a] = v[3 * i + a];
      }
    const hid_t a = H5Aopen(g, "time", H5P_DEFAULT);
    if (a < 0 || H5Aread(a, H5T_NATIVE_DOUBLE, &d.time) < 0)
      throw std::runtime_error(fmt::format("{}: no time attribute", where));
    H5Aclose(a);
  } catch (...) {
    H5Gclose(g);
    throw;
  }
  H5Gclose(g);
  return d;
}

} // namespace isph
