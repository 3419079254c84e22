// CG with BoomerAMG over every rank (linear/distributed_amg_cg.hpp) against an exact answer: the
// 5-point Laplacian of an m x m grid with Dirichlet boundaries, rows split over the ranks in
// blocks (a rank's last rows couple to the next rank's first ones), b = A x for a known x.
#include "linear/distributed_amg_cg.hpp"
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

TEST(DistributedAmgCg, SolvesTheLaplacianSplitOverTheRanks) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  constexpr int m = 96, N = m * m;
  const int first = static_cast<int>(static_cast<long>(N) * rank / ranks);
  const int last = static_cast<int>(static_cast<long>(N) * (rank + 1) / ranks);
  const auto exact = [](int k) { // a smooth field plus a rough part, both exact on the grid
    const double x = (k % m + 1.0) / (m + 1), y = (k / m + 1.0) / (m + 1);
    return std::sin(3.0 * x) * std::cos(2.0 * y) + 0.01 * ((k * 7919) % 13);
  };
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd b(last - first), p = Eigen::VectorXd::Zero(last - first);
  for (int k = first; k < last; ++k) {
    const int i = k % m, j = k / m;
    double Ax = 4.0 * exact(k);
    entries.emplace_back(k - first, k, 4.0);
    for (const auto& [di, dj] : {std::pair{-1, 0}, {1, 0}, {0, -1}, {0, 1}}) {
      if (i + di < 0 || i + di >= m || j + dj < 0 || j + dj >= m) continue; // p = 0 outside
      const int q = k + di + dj * m;
      entries.emplace_back(k - first, q, -1.0);
      Ax -= exact(q);
    }
    b[k - first] = Ax;
  }
  isph::CsrMatrix A(last - first, N);
  A.setFromTriplets(entries.begin(), entries.end());
  const isph::AmgResult r = isph::solve_distributed(MPI_COMM_WORLD, A, b, p, 1e-10, 200);
  double worst = 0.0;
  for (int k = first; k < last; ++k)
    worst = std::max(worst, std::abs(p[k - first] - exact(k)));
  double worst_all = 0.0;
  MPI_Allreduce(&worst, &worst_all, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  if (rank == 0)
    std::printf("%d ranks: %d iterations, largest error %.2e\n", ranks, r.iterations, worst_all);
  EXPECT_TRUE(r.converged);
  // The relative residual 1e-10 bounds the error by cond(A) 1e-10 |x| (cond ~ 4e3 at m = 96).
  EXPECT_LT(worst_all, 1e-6);
  EXPECT_LE(r.iterations, 30); // one V-cycle a step: iterations about independent of m and ranks
}
