// The main of the MPI tests (mpi_tests, run by ctest under mpiexec on 1, 2 and 3 ranks): MPI
// around GoogleTest, one report (rank 0's), and a failure on any rank fails every rank.
#include <gtest/gtest.h>
#include <mpi.h>

namespace {
int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
} // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  if (rank() != 0) // one report: rank 0's (a failure on any rank still fails the run)
    delete ::testing::UnitTest::GetInstance()->listeners().Release(
        ::testing::UnitTest::GetInstance()->listeners().default_result_printer());
  const int failed = RUN_ALL_TESTS();
  int any = 0;
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return any;
}
