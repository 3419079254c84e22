#include "isph/io/output.hpp"
#include "isph/version.hpp"
#include <algorithm>
#include <fmt/format.h>
#include <fmt/os.h>
#include <fstream>
#include <hdf5.h>
#include <stdexcept>

namespace isph {

namespace fs = std::filesystem;

namespace {

void check(herr_t status, const char* what) {
  if (status < 0) throw std::runtime_error(fmt::format("HDF5 error while writing {}", what));
}

/// Where this process's rows go in a dataset that all of the writers' rows fill, one after the
/// other in rank order, and the transfer property: one process (`comm` null) writes all of it.
struct Rows {
  hsize_t first = 0, count = 0, total = 0;
  hid_t transfer = H5P_DEFAULT; ///< collective MPI-IO over several ranks
};

void write_dataset(hid_t group, const char* name, hid_t type, const void* data, const Rows& rows,
                   hsize_t cols) {
  const hsize_t dims[2] = {rows.total, cols}, start[2] = {rows.first, 0},
                count[2] = {rows.count, cols};
  const int rank = cols == 1 ? 1 : 2;
  const hid_t space = H5Screate_simple(rank, dims, nullptr);
  const hid_t set = H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) throw std::runtime_error(fmt::format("HDF5: cannot create dataset {}", name));
  const hid_t mine = H5Screate_simple(rank, count, nullptr);
  check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr), name);
  check(H5Dwrite(set, type, mine, space, rows.transfer, data), name);
  H5Sclose(mine);
  H5Dclose(set);
  H5Sclose(space);
}

/// A text attribute of `object` (collective over several ranks: every rank writes the same).
void write_text_attribute(hid_t object, const char* name, const std::string& text) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  check(H5Tset_size(type, text.size() + 1), name); // with its terminating null
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name, type, scalar, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(attr, type, text.c_str()), name);
  H5Aclose(attr);
  H5Sclose(scalar);
  H5Tclose(type);
}

/// File access over the ranks of `comm` (MPI-IO), or the default for one process.
hid_t file_access(MPI_Comm comm) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  if (comm != MPI_COMM_NULL) check(H5Pset_fapl_mpio(fapl, comm, MPI_INFO_NULL), "MPI-IO access");
  return fapl;
}

/// `comm` when it has several ranks, else null.
MPI_Comm writers(MPI_Comm comm) {
  int size = 1;
  if (comm != MPI_COMM_NULL) MPI_Comm_size(comm, &size);
  return size > 1 ? comm : MPI_COMM_NULL;
}

bool writes_index(MPI_Comm comm) {
  int rank = 0;
  if (comm != MPI_COMM_NULL) MPI_Comm_rank(comm, &rank);
  return rank == 0;
}

std::string frame_name(std::size_t k) {
  return fmt::format("frame_{:05d}", k);
}

} // namespace

namespace {

/// Where frame k lives: DIR/frames/frame_NNNNN.h5, relative to the run directory.
fs::path frame_file(std::size_t k) {
  return fs::path("frames") / (frame_name(k) + ".h5");
}

/// Where a file is written before put_in_place() renames it: `path` + ".tmp".
fs::path aside(const fs::path& path) {
  fs::path tmp = path;
  tmp += ".tmp";
  return tmp;
}

/// `path` renamed into place from aside(path) (rank 0's part over several ranks).
void put_in_place(const fs::path& path) {
  fs::rename(aside(path), path);
}

} // namespace

FrameWriter::FrameWriter(const fs::path& dir, MPI_Comm comm) : dir_(dir), comm_(writers(comm)) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (writes_index(comm_)) {
    fs::create_directories(dir_);
    fs::remove_all(dir_ / "frames"); // an earlier run's
    fs::create_directories(dir_ / "frames");
    write_index();
    write_xdmf();
  }
  if (comm_ != MPI_COMM_NULL) MPI_Barrier(comm_);
}

FrameWriter::FrameWriter(const fs::path& dir, int keep, MPI_Comm comm)
    : dir_(dir), comm_(writers(comm)) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  for (int k = 0; k < keep; ++k) {
    const fs::path path = dir_ / frame_file(k);
    const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
    H5Pset_file_locking(access, false, true);
    const hid_t f = fs::is_regular_file(path) ? H5Fopen(path.c_str(), H5F_ACC_RDONLY, access) : -1;
    H5Pclose(access);
    hsize_t dims[2] = {0, 0};
    double time = 0.0;
    bool ok = false, has_c = false;
    if (f >= 0) {
      const hid_t set = H5Dopen2(f, "position", H5P_DEFAULT);
      const hid_t space = set < 0 ? -1 : H5Dget_space(set);
      const hid_t attr = H5Aopen(f, "time", H5P_DEFAULT);
      ok = space >= 0 && H5Sget_simple_extent_dims(space, dims, nullptr) == 2 && attr >= 0 &&
           H5Aread(attr, H5T_NATIVE_DOUBLE, &time) >= 0;
      has_c = H5Lexists(f, "concentration", H5P_DEFAULT) > 0;
      if (attr >= 0) H5Aclose(attr);
      if (space >= 0) H5Sclose(space);
      if (set >= 0) H5Dclose(set);
      H5Fclose(f);
    }
    if (!ok)
      throw std::runtime_error(
          fmt::format("{} lacks frame {} ({}, or it is unreadable), which the checkpoint follows",
                      dir_.string(), k, frame_file(k).string()));
    frames_.push_back({time, static_cast<std::size_t>(dims[0]), has_c});
  }
  if (comm_ != MPI_COMM_NULL) MPI_Barrier(comm_); // every rank has read them
  if (!writes_index(comm_)) return;
  for (std::size_t k = keep; fs::exists(dir_ / frame_file(k)); ++k)
    fs::remove(dir_ / frame_file(k)); // after the checkpoint
  write_index();
  write_xdmf();
}

FrameWriter::~FrameWriter() = default;

template <int D>
void FrameWriter::write(const Particles<D>& p, double time,
                        const std::vector<double>& concentration, std::size_t rows) {
  const std::size_t n = std::min(rows, p.size());
  Rows at;
  at.count = at.total = n;
  if (comm_ != MPI_COMM_NULL) {
    const unsigned long long mine = n;
    unsigned long long before = 0, all = 0;
    MPI_Exscan(&mine, &before, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
    MPI_Allreduce(&mine, &all, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, comm_);
    at.first = writes_index(comm_) ? 0 : before; // MPI_Exscan leaves rank 0's undefined
    at.total = all;
    at.transfer = H5Pcreate(H5P_DATASET_XFER);
    check(H5Pset_dxpl_mpio(at.transfer, H5FD_MPIO_COLLECTIVE), "collective transfer");
  }
  // The frame is written aside, closed and renamed into place, then the index names it: a kill
  // at any moment leaves every frame the index (and the XDMF) lists whole.
  const fs::path path = dir_ / frame_file(frames_.size()), tmp = aside(path);
  const hid_t fapl = file_access(comm_);
  const hid_t g = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (g < 0) throw std::runtime_error(fmt::format("cannot create {}", tmp.string()));
  std::vector<double> xyz(3 * n, 0.0), uvw(3 * n, 0.0);
  std::vector<double> stress(6 * n, 0.0);
  std::vector<int> phase(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < D; ++a) {
      xyz[3 * i + a] = p.x[i][a];
      uvw[3 * i + a] = p.v[i][a];
    }
    if (i < p.stress.size()) {
      const auto s = voigt<D>(p.stress[i]);
      std::copy(s.begin(), s.end(), stress.begin() + 6 * i);
    }
    phase[i] = static_cast<int>(p.phase[i]);
  }
  write_dataset(g, "position", H5T_NATIVE_DOUBLE, xyz.data(), at, 3);
  write_dataset(g, "velocity", H5T_NATIVE_DOUBLE, uvw.data(), at, 3);
  write_dataset(g, "pressure", H5T_NATIVE_DOUBLE, p.p.data(), at, 1);
  write_dataset(g, "density", H5T_NATIVE_DOUBLE, p.rho.data(), at, 1);
  write_dataset(g, "phase", H5T_NATIVE_INT, phase.data(), at, 1);
  write_dataset(g, "id", H5T_NATIVE_UINT32, p.id.data(), at, 1);
  write_dataset(g, "body", H5T_NATIVE_UINT16, p.body.data(), at, 1);
  write_dataset(g, "stress", H5T_NATIVE_DOUBLE, stress.data(), at, 6);
  bool has_c = !concentration.empty() && concentration.size() >= n;
  if (comm_ != MPI_COMM_NULL) // a rank that owns no particle passes none
    MPI_Allreduce(MPI_IN_PLACE, &has_c, 1, MPI_CXX_BOOL, MPI_LOR, comm_);
  if (has_c) write_dataset(g, "concentration", H5T_NATIVE_DOUBLE, concentration.data(), at, 1);
  if (at.transfer != H5P_DEFAULT) H5Pclose(at.transfer);
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(g, "time", H5T_NATIVE_DOUBLE, scalar, H5P_DEFAULT, H5P_DEFAULT);
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &time), "time attribute");
  H5Aclose(attr);
  H5Sclose(scalar);
  check(H5Fclose(g), "the frame's file");
  if (comm_ != MPI_COMM_NULL) MPI_Barrier(comm_); // every rank's rows are in it
  frames_.push_back({time, static_cast<std::size_t>(at.total), has_c});
  if (!writes_index(comm_)) return;
  put_in_place(path);
  write_index();
  write_xdmf();
}

void FrameWriter::write_index() const {
  // Written aside and renamed into place: a kill leaves the last index whole.
  const fs::path path = dir_ / "particles.h5", tmp = aside(path);
  const hid_t f = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw std::runtime_error(fmt::format("cannot create {}", tmp.string()));
  write_text_attribute(f, "isph_version", version());
  write_text_attribute(f, "isph_revision", revision());
  for (std::size_t k = 0; k < frames_.size(); ++k)
    check(H5Lcreate_external(frame_file(k).c_str(), "/", f, frame_name(k).c_str(), H5P_DEFAULT,
                             H5P_DEFAULT),
          "a frame's link");
  check(H5Fclose(f), "particles.h5");
  put_in_place(path);
}

void FrameWriter::write_xdmf() const {
  if (!writes_index(comm_)) return;
  std::string x =
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t k = 0; k < frames_.size(); ++k) {
    const auto name = frame_name(k);
    const auto n = frames_[k].count;
    auto item = [&](const char* set, const char* type, int precision, int cols) {
      const auto dims = cols == 1 ? fmt::format("{}", n) : fmt::format("{} {}", n, cols);
      return fmt::format("<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" "
                         "Format=\"HDF\">{}:/{}</DataItem>",
                         dims, type, precision, frame_file(k).string(), set);
    };
    x += fmt::format("   <Grid Name=\"{}\" GridType=\"Uniform\">\n    <Time Value=\"{:.9g}\"/>\n",
                     name, frames_[k].time);
    x += fmt::format("    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" "
                     "NodesPerElement=\"1\"/>\n",
                     n);
    x += fmt::format("    <Geometry GeometryType=\"XYZ\">{}</Geometry>\n",
                     item("position", "Float", 8, 3));
    x += fmt::format("    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">{}"
                     "</Attribute>\n",
                     item("velocity", "Float", 8, 3));
    for (auto [set, type, prec] : {std::tuple{"pressure", "Float", 8},
                                   {"density", "Float", 8},
                                   {"phase", "Int", 4},
                                   {"id", "UInt", 4},
                                   {"body", "UInt", 2}})
      x += fmt::format("    <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Node\">{}"
                       "</Attribute>\n",
                       set, item(set, type, prec, 1));
    if (frames_[k].concentration)
      x += fmt::format("    <Attribute Name=\"concentration\" AttributeType=\"Scalar\" "
                       "Center=\"Node\">{}</Attribute>\n",
                       item("concentration", "Float", 8, 1));
    x += fmt::format("    <Attribute Name=\"stress\" AttributeType=\"Tensor6\" Center=\"Node\">{}"
                     "</Attribute>\n",
                     item("stress", "Float", 8, 6));
    x += "   </Grid>\n";
  }
  x += "  </Grid>\n </Domain>\n</Xdmf>\n";
  const fs::path path = dir_ / "particles.xmf", tmp = aside(path);
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << x;
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", tmp.string()));
  }
  put_in_place(path);
}

template void FrameWriter::write<2>(const Particles<2>&, double, const std::vector<double>&,
                                    std::size_t);
template void FrameWriter::write<3>(const Particles<3>&, double, const std::vector<double>&,
                                    std::size_t);

namespace {

/// Cuts `file` back to its first `bytes` bytes; std::runtime_error when it is missing or shorter.
void truncate_log(const fs::path& file, std::uint64_t bytes) {
  std::error_code e;
  const auto size = fs::file_size(file, e);
  if (e || size < bytes)
    throw std::runtime_error(
        fmt::format("{} is {} than the checkpoint says it was ({} bytes)", file.string(),
                    e ? "missing or unreadable, not longer" : "shorter", bytes));
  fs::resize_file(file, bytes);
}

} // namespace

CsvLog::CsvLog(const fs::path& file, std::uint64_t keep_bytes) : file_(file), bytes_(keep_bytes) {
  truncate_log(file, keep_bytes);
  f_ = std::fopen(file.c_str(), "ab");
  if (!f_) throw std::runtime_error(fmt::format("cannot append to {}", file.string()));
}

CsvLog::CsvLog(const fs::path& file, const std::string& header) : file_(file) {
  f_ = std::fopen(file.c_str(), "w");
  if (!f_) throw std::runtime_error(fmt::format("cannot create {}", file.string()));
  pending_ = header;
  flush();
}

CsvLog::~CsvLog() {
  if (!f_) return;
  std::fwrite(pending_.data(), 1, pending_.size(), f_);
  std::fclose(f_);
}

void CsvLog::flush() {
  if (!pending_.empty() && std::fwrite(pending_.data(), 1, pending_.size(), f_) != pending_.size())
    throw std::runtime_error(
        fmt::format("cannot write {} (disk full?)", file_.filename().string()));
  std::fflush(f_);
  bytes_ += pending_.size();
  pending_.clear();
}

const std::vector<std::string>& DiagnosticsLog::columns() {
  static const std::vector<std::string> names{"step",
                                              "time",
                                              "dt",
                                              "particles",
                                              "ppe_unknowns",
                                              "ppe_iterations",
                                              "ppe_residual",
                                              "max_speed",
                                              "kinetic_energy",
                                              "total_mass",
                                              "wall_seconds",
                                              "neighbour_seconds",
                                              "ppe_assemble_seconds",
                                              "ppe_solve_seconds",
                                              "other_seconds",
                                              "viscous_iterations",
                                              "viscous_seconds",
                                              "soil_mass",
                                              "soil_particles",
                                              "solid_substeps",
                                              "coupling_iterations",
                                              "coupling_residual",
                                              "removed_particles",
                                              "removed_mass",
                                              "ppe_solves"};
  return names;
}

std::vector<std::string> DiagnosticsLog::units(int dimensions) {
  const std::string per_width = dimensions == 2 ? "/m" : "";
  return {"",
          "s",
          "s",
          "",
          "",
          "",
          "",
          "m/s",
          "J" + per_width,
          "kg" + per_width,
          "s",
          "s",
          "s",
          "s",
          "s",
          "",
          "s",
          "kg" + per_width,
          "",
          "",
          "",
          "m/s",
          "",
          "kg" + per_width,
          ""};
}

DiagnosticsLog::DiagnosticsLog(const fs::path& file)
    : log_(file, fmt::format("{}\n", fmt::join(columns(), ","))) {}

void DiagnosticsLog::row(const StepStats& s) {
  log_.row(fmt::format(
      "{},{:.9g},{:.6g},{},{},{},{:.3e},{:.6g},{:.6g},{:.12g},{:.4g},{:.4g},{:.4g},{:.4g},{:"
      ".4g},{},"
      "{:.4g},{:.12g},{},{},{},{:.3e},{},{:.12g},{}\n",
      s.step, s.time, s.dt, s.particles, s.ppe.unknowns, s.ppe.iterations, s.ppe.residual,
      s.max_speed, s.kinetic_energy, s.total_mass, s.wall_seconds, s.neighbour_seconds,
      s.ppe.assemble_seconds, s.ppe.solve_seconds, s.other_seconds, s.viscous.iterations,
      s.viscous.seconds, s.soil_mass, s.soil_particles, s.solid_substeps, s.coupling_iterations,
      s.coupling_residual, s.removed_particles, s.removed_mass, s.ppe.solves));
}

} // namespace isph
