// The domain decomposition (parallel/decomposition.hpp) on 1, 2 and 3 ranks (ctest runs this
// binary under mpiexec): no particle lost or doubled by a partition or a migration, every field
// carried bit for bit, each particle on the rank whose region holds it, and a ghost layer that
// holds every neighbour within its width. Checked against the whole store gathered on every rank.
#include "isph/core/operators.hpp"
#include "isph/parallel/decomposition.hpp"
#include <cstdio>
#include <gtest/gtest.h>
#include <map>
#include <mpi.h>

namespace {

/// Another pressure condition than c (a field changed by a phase of the step).
isph::PressureCondition flipped(isph::PressureCondition c) {
  return c == isph::PressureCondition::Solved ? isph::PressureCondition::DryWall
                                              : isph::PressureCondition::Solved;
}

int rank_of_world() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int ranks_of_world() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

// A lattice of n^D particles with every field set from its id (distinct values per field).
template <int D>
isph::Particles<D> lattice(int n, double dx) {
  isph::Particles<D> P;
  const int count = D == 2 ? n * n : n * n * n;
  for (int k = 0; k < count; ++k) {
    isph::Vec<D> x;
    for (int a = 0, rest = k; a < D; ++a, rest /= n)
      x[a] = (rest % n + 0.5) * dx + 0.1 * dx * std::sin(k + a); // not a perfect lattice
    const isph::Vec<D> v = isph::Vec<D>::Constant(0.001 * k);
    P.add(x, v, 1.0 + 1e-3 * k, 1000.0 + k % 3, static_cast<isph::Phase>(k % 5), k % 7);
    P.p.back() = 3.0 * k;
    P.rho.back() = 999.0 + 1e-4 * k;
    P.mu.back() = 1e-3 * (k % 11);
    P.mu_t.back() = 1e-5 * k;
    P.pressure_condition.back() = static_cast<isph::PressureCondition>(k % 5);
    P.stress.back() = isph::Mat<D>::Constant(0.5 * k);
  }
  return P;
}

// Every rank's particles, gathered on every rank, by id: (owner rank, slot) and the bytes of the
// fields compared (x, v, p, m, phase, body, stress: one of each element type).
template <int D>
struct Gathered {
  std::map<std::uint32_t, int> owner;
  std::map<std::uint32_t, long> number; ///< the global number: the owner's first plus the slot
  std::map<std::uint32_t, isph::Vec<D>> x;
  long total = 0;
};

template <int D>
Gathered<D> gather_all(const isph::Particles<D>& P) {
  const int ranks = ranks_of_world();
  int mine = static_cast<int>(P.size());
  std::vector<int> count(ranks), at(ranks, 0);
  MPI_Allgather(&mine, 1, MPI_INT, count.data(), 1, MPI_INT, MPI_COMM_WORLD);
  for (int r = 1; r < ranks; ++r)
    at[r] = at[r - 1] + count[r - 1];
  const int total = at[ranks - 1] + count[ranks - 1];
  std::vector<std::uint32_t> ids(total);
  MPI_Allgatherv(P.id.data(), mine, MPI_UINT32_T, ids.data(), count.data(), at.data(), MPI_UINT32_T,
                 MPI_COMM_WORLD);
  std::vector<double> xs(static_cast<std::size_t>(total) * D);
  std::vector<int> cd(ranks), ad(ranks);
  for (int r = 0; r < ranks; ++r)
    cd[r] = count[r] * D, ad[r] = at[r] * D;
  std::vector<double> mine_x(P.size() * D);
  for (std::size_t i = 0; i < P.size(); ++i)
    for (int a = 0; a < D; ++a)
      mine_x[i * D + a] = P.x[i][a];
  MPI_Allgatherv(mine_x.data(), mine * D, MPI_DOUBLE, xs.data(), cd.data(), ad.data(), MPI_DOUBLE,
                 MPI_COMM_WORLD);
  Gathered<D> g;
  g.total = total;
  for (int r = 0; r < ranks; ++r)
    for (int k = at[r]; k < at[r] + count[r]; ++k) {
      EXPECT_EQ(g.owner.count(ids[k]), 0u) << "particle " << ids[k] << " on two ranks";
      g.owner[ids[k]] = r;
      g.number[ids[k]] = k; // ranks' blocks in rank order: the global numbering
      for (int a = 0; a < D; ++a)
        g.x[ids[k]][a] = xs[static_cast<std::size_t>(k) * D + a];
    }
  return g;
}

// Every field of every particle equals the lattice's (by id), bit for bit.
template <int D>
void expect_fields_carried(const isph::Particles<D>& P, const isph::Particles<D>& reference_all) {
  for (std::size_t i = 0; i < P.size(); ++i) {
    const std::uint32_t k = P.id[i];
    EXPECT_EQ(P.v[i], reference_all.v[k]);
    EXPECT_EQ(P.p[i], reference_all.p[k]);
    EXPECT_EQ(P.rho[i], reference_all.rho[k]);
    EXPECT_EQ(P.rho0[i], reference_all.rho0[k]);
    EXPECT_EQ(P.m[i], reference_all.m[k]);
    EXPECT_EQ(P.mu[i], reference_all.mu[k]);
    EXPECT_EQ(P.mu_t[i], reference_all.mu_t[k]);
    EXPECT_EQ(P.phase[i], reference_all.phase[k]);
    EXPECT_EQ(P.pressure_condition[i], reference_all.pressure_condition[k]);
    EXPECT_EQ(P.body[i], reference_all.body[k]);
    EXPECT_EQ(P.stress[i], reference_all.stress[k]);
  }
}

// The lattice on rank 0, the others empty, as a scene is seeded.
template <int D>
isph::Particles<D> seeded_on_rank_0(int n, double dx) {
  return rank_of_world() == 0 ? lattice<D>(n, dx) : isph::Particles<D>();
}

template <int D>
void partition_and_migrate(isph::PartitionMethod method, int n) {
  const double dx = 0.01;
  isph::Particles<D> P = seeded_on_rank_0<D>(n, dx);
  isph::Particles<D> all = lattice<D>(n, dx); // the reference, on every rank, by id
  const long count = static_cast<long>(all.size());
  isph::Decomposition<D> dd(MPI_COMM_WORLD, method);
  for (int round = 0; round < 2; ++round) {
    const isph::MigrationStats st = dd.partition(P);
    const Gathered<D> g = gather_all(P);
    std::printf("rank %d of %d, partition %d: sent %ld, received %ld, owns %ld, imbalance %.3f\n",
                dd.rank(), dd.size(), round, st.sent, st.received, st.owned, st.imbalance);
    EXPECT_EQ(g.total, count);
    EXPECT_EQ(static_cast<long>(g.owner.size()), count); // every id once
    EXPECT_LE(st.imbalance, 1.06);
    expect_fields_carried(P, all);
    // Each particle lies in its own rank's region (a point's box touches that rank).
    for (std::size_t i = 0; i < P.size(); ++i) {
      const auto touching = dd.ranks_touching(P.x[i], P.x[i]);
      EXPECT_NE(std::find(touching.begin(), touching.end(), dd.rank()), touching.end());
    }
    // Then the particles move (a shear flow), so that the next partition migrates some again.
    for (std::size_t i = 0; i < P.size(); ++i)
      P.x[i][0] += 0.3 * n * dx * std::sin(3.0 * P.x[i][1] / (n * dx));
    for (const auto& [id, x] : gather_all(P).x)
      all.x[id] = x;
  }
}

// The ghost layer against brute force: every particle of another rank within `width` (per
// coordinate) of one this rank owns is among its ghosts, with its fields, and no ghost is its own.
template <int D>
void ghost_layer(isph::PartitionMethod method, int n) {
  const double dx = 0.01, width = 3.3 * dx;
  isph::Particles<D> P = seeded_on_rank_0<D>(n, dx);
  isph::Decomposition<D> dd(MPI_COMM_WORLD, method);
  dd.partition(P);
  const isph::GhostLayer<D> layer = dd.ghosts(P, width);
  const isph::Particles<D>& G = layer.particles;
  const Gathered<D> g = gather_all(P);
  std::map<std::uint32_t, std::size_t> ghost;
  for (std::size_t k = 0; k < G.size(); ++k) {
    EXPECT_EQ(ghost.count(G.id[k]), 0u) << "ghost " << G.id[k] << " twice";
    ghost[G.id[k]] = k;
    EXPECT_NE(g.owner.at(G.id[k]), dd.rank());
    EXPECT_EQ(G.x[k], g.x.at(G.id[k]));
    EXPECT_EQ(layer.global[k], g.number.at(G.id[k]));
  }
  long needed = 0;
  for (const auto& [id, x] : g.x) {
    if (g.owner.at(id) == dd.rank()) continue;
    bool near = false;
    for (std::size_t i = 0; i < P.size() && !near; ++i)
      near = (P.x[i] - x).cwiseAbs().maxCoeff() <= width;
    if (!near) continue;
    ++needed;
    EXPECT_EQ(ghost.count(id), 1u) << "neighbour " << id << " missing from rank " << dd.rank();
  }
  std::printf("rank %d of %d: owns %zu, %zu ghosts (%ld needed)\n", dd.rank(), dd.size(), P.size(),
              G.size(), needed);
  if (ranks_of_world() > 1) {
    EXPECT_GT(needed, 0); // the layer is exercised
  }
}

// The ghosts follow their owners: after the owned particles move and change, a refresh along the
// layer's plan gives every ghost its owner's new fields (the same ghosts, in the same order).
template <int D>
void ghosts_refreshed(int n) {
  const double dx = 0.01, width = 3.3 * dx;
  isph::Particles<D> P = seeded_on_rank_0<D>(n, dx);
  isph::Decomposition<D> dd(MPI_COMM_WORLD, isph::PartitionMethod::RCB);
  dd.partition(P);
  isph::GhostLayer<D> layer = dd.ghosts(P, width);
  const std::vector<std::uint32_t> ids = layer.particles.id;
  for (std::size_t i = 0; i < P.size(); ++i) { // a phase of the step
    P.x[i] += isph::Vec<D>::Constant(0.1 * dx);
    P.v[i] *= -2.0;
    P.p[i] = 7.0 * P.id[i] + dd.rank();
    P.pressure_condition[i] = flipped(P.pressure_condition[i]);
  }
  dd.refresh(P, layer);
  EXPECT_EQ(layer.particles.id, ids);
  if (dd.size() > 1) {
    EXPECT_GT(ids.size(), 0u); // the refresh is exercised
  }
  const isph::Particles<D> moved = lattice<D>(n, dx);
  std::map<std::uint32_t, int> owner = gather_all(P).owner;
  for (std::size_t k = 0; k < layer.particles.size(); ++k) {
    const std::uint32_t id = layer.particles.id[k];
    EXPECT_EQ(layer.particles.x[k], moved.x[id] + isph::Vec<D>::Constant(0.1 * dx));
    EXPECT_EQ(layer.particles.v[k], -2.0 * moved.v[id]);
    EXPECT_EQ(layer.particles.p[k], 7.0 * id + owner.at(id));
    EXPECT_EQ(layer.particles.pressure_condition[k], flipped(moved.pressure_condition[id]));
  }
}

// An SPH sum over owned + ghost particles: the kernel sum sum_j V_j W_ij of every owned particle,
// its neighbours found among its rank's owned particles and ghosts (a layer one kernel support
// wide), equals the one-rank sum over the whole lattice (up to the order of the terms), also
// beside the cuts. The lattice's masses and densities vary, so every neighbour's volume counts.
template <int D>
void kernel_sums_over_ghosts(isph::PartitionMethod method, int n) {
  const double dx = 0.01;
  const isph::Kernel W(isph::KernelType::Quintic, D, dx);
  isph::Domain<D> domain;
  domain.lo = isph::Vec<D>::Constant(-dx);
  domain.hi = isph::Vec<D>::Constant((n + 1) * dx);
  const auto sums = [&](isph::Particles<D>& P, std::size_t count) {
    isph::NeighbourList<D> lists;
    lists.build(P.x, domain, W);
    const isph::SphContext<D> c{P, lists, W, domain};
    std::map<std::uint32_t, double> out;
    for (std::size_t i = 0; i < count; ++i)
      out[P.id[i]] = isph::kernel_sum(c, i);
    return out;
  };
  isph::Particles<D> all = lattice<D>(n, dx);
  const std::map<std::uint32_t, double> reference = sums(all, all.size());
  isph::Particles<D> local = seeded_on_rank_0<D>(n, dx);
  isph::Decomposition<D> dd(MPI_COMM_WORLD, method);
  dd.partition(local);
  const std::size_t owned = local.size();
  local.append(dd.ghosts(local, W.support()).particles);
  double worst = 0.0;
  for (const auto& [id, sum] : sums(local, owned))
    worst = std::max(worst, std::abs(sum - reference.at(id)) / reference.at(id));
  EXPECT_LT(worst, 1e-13);
}

} // namespace

TEST(Decomposition, RcbPartitionsAndMigratesEveryParticleOnce2D) {
  partition_and_migrate<2>(isph::PartitionMethod::RCB, 40);
}
TEST(Decomposition, HsfcPartitionsAndMigratesEveryParticleOnce3D) {
  partition_and_migrate<3>(isph::PartitionMethod::HSFC, 12);
}
TEST(Decomposition, RcbGhostLayerHoldsEveryNeighbour2D) {
  ghost_layer<2>(isph::PartitionMethod::RCB, 40);
}
TEST(Decomposition, RcbGhostLayerHoldsEveryNeighbour3D) {
  ghost_layer<3>(isph::PartitionMethod::RCB, 12);
}
TEST(Decomposition, GhostsFollowTheirOwnersOnRefresh2D) {
  ghosts_refreshed<2>(40);
}
TEST(Decomposition, GhostsFollowTheirOwnersOnRefresh3D) {
  ghosts_refreshed<3>(12);
}
TEST(Decomposition, KernelSumsOverGhostsAreTheOneRankSums2D) {
  kernel_sums_over_ghosts<2>(isph::PartitionMethod::RCB, 40);
}
TEST(Decomposition, KernelSumsOverGhostsAreTheOneRankSums3D) {
  kernel_sums_over_ghosts<3>(isph::PartitionMethod::HSFC, 12);
}
