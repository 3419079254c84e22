// The chain a distributed PPE takes, on 1, 2 and 3 ranks: Zoltan's partition, the ghost layer
// with its global numbers, rows assembled for the owned particles from their neighbours among
// owned and ghosts (columns in the global numbering), and CG with BoomerAMG over the ranks. The
// system: A = I + L, L the graph Laplacian of the kernel weights W_ij (symmetric positive
// definite, an SPH Laplacian's pattern), b = A x for a known x, so the answer is exact.
#include "isph/core/neighbours.hpp"
#include "isph/core/sph.hpp"
#include "isph/parallel/decomposition.hpp"
#include "linear/distributed_amg_cg.hpp"
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>

namespace {

template <int D>
void solve_over_ranks(int n) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const double dx = 0.01;
  const isph::Kernel kernel(isph::KernelType::Quintic, D, dx);
  isph::Domain<D> domain;
  domain.lo = isph::Vec<D>::Constant(-dx);
  domain.hi = isph::Vec<D>::Constant((n + 1) * dx);
  // The lattice, seeded on rank 0; x_exact a smooth field plus a rough part, by id.
  isph::Particles<D> P;
  const int count = D == 2 ? n * n : n * n * n;
  if (rank == 0)
    for (int k = 0; k < count; ++k) {
      isph::Vec<D> x;
      for (int a = 0, rest = k; a < D; ++a, rest /= n)
        x[a] = (rest % n + 0.5) * dx + 0.1 * dx * std::sin(k + a);
      P.add(x, isph::Vec<D>::Zero(), 1.0, 1000.0, isph::Phase::Water);
    }
  const auto exact = [](std::uint32_t id, const isph::Vec<D>& x) {
    return std::sin(20.0 * x[0]) * std::cos(15.0 * x[1]) + 0.01 * ((id * 7919u) % 13u);
  };
  isph::Decomposition<D> dd(MPI_COMM_WORLD, isph::PartitionMethod::RCB);
  dd.partition(P);
  const std::size_t owned = P.size();
  const long first = isph::first_numbers(MPI_COMM_WORLD, static_cast<long>(owned))[rank];
  const isph::GhostLayer<D> layer = dd.ghosts(P, kernel.support());
  std::vector<long> global(owned);
  for (std::size_t i = 0; i < owned; ++i)
    global[i] = first + static_cast<long>(i);
  global.insert(global.end(), layer.global.begin(), layer.global.end());
  P.append(layer.particles);

  isph::NeighbourList<D> lists;
  lists.build(P.x, domain, kernel);
  const isph::SphContext<D> c{P, lists, kernel, domain};
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd b(owned), p = Eigen::VectorXd::Zero(owned);
  for (std::size_t i = 0; i < owned; ++i) {
    const double xi = exact(P.id[i], P.x[i]);
    double diagonal = 1.0, Ax = xi;
    c.for_each_pair(i, [&](const isph::Pair<D>& q) {
      const double w = q.W / kernel.W(0.0);
      diagonal += w;
      Ax += w * (xi - exact(P.id[q.j], P.x[q.j]));
      entries.emplace_back(static_cast<int>(i), static_cast<int>(global[q.j]), -w);
    });
    entries.emplace_back(static_cast<int>(i), static_cast<int>(global[i]), diagonal);
    b[static_cast<Eigen::Index>(i)] = Ax;
  }
  isph::CsrMatrix A(static_cast<int>(owned), count);
  A.setFromTriplets(entries.begin(), entries.end());
  const isph::AmgResult r = isph::solve_distributed(MPI_COMM_WORLD, A, b, p, 1e-12, 200);
  double worst = 0.0, worst_all = 0.0;
  for (std::size_t i = 0; i < owned; ++i)
    worst = std::max(worst, std::abs(p[static_cast<Eigen::Index>(i)] - exact(P.id[i], P.x[i])));
  MPI_Allreduce(&worst, &worst_all, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  if (rank == 0)
    std::printf("%dD SPH system on %d ranks: %d iterations, largest error %.2e\n", D, ranks,
                r.iterations, worst_all);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(worst_all, 1e-9); // A = I + L is well conditioned: the residual bounds the error
}

} // namespace

TEST(DistributedPoisson, SphSystemOverGhostsSolvesExactly2D) {
  solve_over_ranks<2>(48);
}
TEST(DistributedPoisson, SphSystemOverGhostsSolvesExactly3D) {
  solve_over_ranks<3>(14);
}
