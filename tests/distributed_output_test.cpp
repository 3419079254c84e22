// The frames over several ranks (parallel HDF5): every rank writes its own particles into the one
// particles.h5, rank after rank; read back with read_frame() it holds every rank's rows in that
// order, every field as written, a concentration only where given, and a resumed file keeps its
// first frames.
#include "isph/io/frame_reader.hpp"
#include "isph/io/output.hpp"
#include <filesystem>
#include <gtest/gtest.h>
#include <mpi.h>

namespace {

namespace fs = std::filesystem;

int rank_of_world(int& size) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return rank;
}

/// Rank r's share: r + 2 owned particles (ids from 100 r), then one ghost, not to be written.
isph::Particles<2> share(int r) {
  isph::Particles<2> P;
  for (int k = 0; k < r + 3; ++k)
    P.add({r + 0.1 * k, -0.5 * k}, {1.0 * k, 1.0 * r}, 1.0, 1000.0 + r,
          k % 2 ? isph::Phase::Water : isph::Phase::Soil, static_cast<std::uint16_t>(r));
  for (int k = 0; k < r + 3; ++k) {
    P.id[k] = static_cast<std::uint32_t>(100 * r + k);
    P.p[k] = 10.0 * r + k;
    P.stress[k] << k, r, r, -k;
  }
  return P;
}

TEST(DistributedOutput, EveryRankWritesItsRowsIntoTheOneFile) {
  int size = 1;
  const int rank = rank_of_world(size);
  // One directory a rank count (ctest -j may run them side by side).
  const fs::path dir =
      fs::temp_directory_path() / ("isph_distributed_output_np" + std::to_string(size));
  if (rank == 0) fs::remove_all(dir);
  MPI_Barrier(MPI_COMM_WORLD);
  const isph::Particles<2> P = share(rank);
  const std::size_t owned = P.size() - 1;
  std::vector<double> c(P.size());
  for (std::size_t k = 0; k < c.size(); ++k)
    c[k] = 0.25 * rank + 0.01 * static_cast<double>(k);
  {
    isph::FrameWriter w(dir, MPI_COMM_WORLD);
    w.write(P, 0.0, c, owned);
    w.write(P, 0.5, {}, owned);
    w.write(P, 1.0, {}, owned);
    EXPECT_EQ(w.frames(), 3);
  }
  {
    isph::FrameWriter w(dir, 2, MPI_COMM_WORLD); // frame 2 came after a checkpoint
    EXPECT_EQ(w.frames(), 2);
    w.write(P, 0.75, {}, owned);
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (rank != 0) return;
  const fs::path file = dir / "particles.h5";
  EXPECT_EQ(isph::frame_times(file), (std::vector<double>{0.0, 0.5, 0.75}));
  const isph::FrameData f = isph::read_frame(file, 0), g = isph::read_frame(file, 2);
  std::size_t row = 0;
  for (int r = 0; r < size; ++r)
    for (int k = 0; k < r + 2; ++k, ++row) {
      ASSERT_LT(row, f.id.size());
      EXPECT_EQ(f.id[row], static_cast<std::uint32_t>(100 * r + k));
      EXPECT_EQ(f.x[row][0], r + 0.1 * k);
      EXPECT_EQ(f.v[row][1], r);
      EXPECT_EQ(f.p[row], 10.0 * r + k);
      EXPECT_EQ(f.body[row], r);
      EXPECT_EQ(f.stress[row][1], -k); // yy
      EXPECT_EQ(f.concentration[row], 0.25 * r + 0.01 * k);
      EXPECT_EQ(g.id[row], f.id[row]);
    }
  EXPECT_EQ(f.id.size(), row);
  EXPECT_TRUE(g.concentration.empty());
}

} // namespace
