#pragma once
/// \file distributed_particles.hpp
/// A rank's particle store in a run over several ranks (docs/parallel.md): the particles it owns,
/// slots [0, owned()), followed by its ghosts, copies of the other ranks' particles within the
/// kernel support plus a skin of its own. Every model then runs on the one store as on one rank;
/// what it computes for a ghost is replaced by the owner's value at the next share(), and sums
/// over particles run over the owned slots only.
#include "isph/core/ranks.hpp"
#include "isph/parallel/decomposition.hpp"
#include <functional>
#include <numeric>
#include <string>

namespace isph {

/// Of a store that every rank of `comm` made alike (the scene seeded on each), the share this rank
/// passes to a Simulation over the ranks: every size-th particle from its rank (on one rank, all).
template <int D>
Particles<D> share_of_seeded(const Particles<D>& all, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  std::vector<std::uint32_t> mine;
  for (std::size_t i = rank; i < all.size(); i += size)
    mine.push_back(static_cast<std::uint32_t>(i));
  return all.gather(mine);
}

/// Every rank's particles `mine` on every rank, sorted by id (the bodies' particles, for what is
/// built from a body's whole: its mass, centre and inertia). Collective.
template <int D>
Particles<D> everyones(MPI_Comm comm, const Particles<D>& mine);

/// The permutation that sorts `ids` ascending: the order of a gathered store whatever the rank
/// count, the partition or the renumbering.
std::vector<std::uint32_t> id_order(const std::vector<std::uint32_t>& ids);

/// This rank's values `mine` on rank 0, after those of the ranks before it (nothing elsewhere).
/// Collective.
template <class T>
std::vector<T> to_root(MPI_Comm comm, const std::vector<T>& mine) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int n = static_cast<int>(mine.size());
  std::vector<int> counts(size, 0), bytes;
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  const std::vector<int> at = byte_blocks<T>(counts, bytes);
  std::vector<T> out(rank == 0 ? (at.back() + bytes.back()) / sizeof(T) : 0);
  MPI_Gatherv(mine.data(), n * static_cast<int>(sizeof(T)), MPI_BYTE, out.data(), bytes.data(),
              at.data(), MPI_BYTE, 0, comm);
  return out;
}

/// Every rank's first `owned` particles of `P` (its owned ones) on rank 0, sorted by id (an empty
/// store elsewhere); `extra` (else null), each rank's values for the slots of P, is replaced by
/// every rank's for those particles in the same order on rank 0. Collective.
template <int D, class T = double>
Particles<D> on_root(MPI_Comm comm, const Particles<D>& P, std::size_t owned,
                     std::vector<T>* extra = nullptr) {
  std::vector<std::uint32_t> first(owned);
  std::iota(first.begin(), first.end(), 0u);
  const Particles<D> mine = P.gather(first);
  Particles<D> all;
  for_each_field_pair(all, mine, [&](auto& to, const auto& from) { to = to_root(comm, from); });
  const std::vector<std::uint32_t> order = id_order(all.id);
  if (extra) {
    extra->resize(owned);
    const std::vector<T> values = to_root(comm, *extra);
    extra->resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      (*extra)[k] = values[order[k]];
  }
  return all.gather(order);
}

template <int D>
class DistributedParticles : public Ranks {
public:
  /// `support`: the kernel's; `skin`: how far particles may move between two migrations (the
  /// ghost layer is support + skin wide, and a migration is due once a particle has moved skin /
  /// 2).
  DistributedParticles(MPI_Comm comm, double support, double skin,
                       PartitionMethod method = PartitionMethod::RCB);

  /// Partitions the particles anew: drops the ghosts of P, moves every owned particle to the rank
  /// whose region holds it (Decomposition::partition, balancing `cost` of each particle where
  /// given, else their counts), lets `reorder` renumber the owned ones (the Morton order, or
  /// nothing), then appends the new ghost layer. Collective.
  MigrationStats migrate(Particles<D>& P,
                         const std::function<void(Particles<D>&)>& reorder = nullptr,
                         const std::function<float(Phase)>& cost = nullptr);
  /// Whether a particle of any rank has moved half the skin since the last migrate(), after which
  /// the ghost layer may miss one of its neighbours. Collective.
  bool migration_due(const Particles<D>& P) const;
  /// Writes the owners' values of every field into the ghosts of P. Collective.
  void share(Particles<D>& P) const;
  /// Keeps of P's owned particles those at the slots `keep` (ascending) and drops its ghosts; a
  /// migrate() must follow before P is read at neighbours.
  void keep_owned(Particles<D>& P, const std::vector<std::uint32_t>& keep);
  using Ranks::share;

private:
  double width_, skin_;
  Decomposition<D> decomposition_;
  bool layered_ = false; ///< P holds a ghost layer after its owned slots (after a migrate())
  std::vector<Vec<D>> x_at_migration_; ///< the owned particles' positions at the last migrate()
};

} // namespace isph
