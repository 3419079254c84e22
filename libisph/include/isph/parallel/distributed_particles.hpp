#pragma once
/// \file distributed_particles.hpp
/// A rank's particle store in a run over several ranks (docs/parallel.md): the particles it owns,
/// slots [0, owned()), followed by its ghosts, copies of the other ranks' particles within the
/// kernel support plus a skin of its own. Every model then runs on the one store as on one rank;
/// what it computes for a ghost is replaced by the owner's value at the next share(), and sums
/// over particles run over the owned slots only.
#include "isph/parallel/decomposition.hpp"
#include "isph/parallel/exchange.hpp"
#include <functional>
#include <numeric>
#include <string>

namespace isph {

/// What a rank's ghost layer costs a refresh of every field (the halo of docs/performance.md).
struct HaloStats {
  long ghosts = 0;                ///< particles this rank holds as ghosts
  long sent = 0;                  ///< copies of its particles it sends to other ranks' layers
  int neighbours = 0;             ///< ranks it receives ghosts from
  double bytes_per_refresh = 0.0; ///< what it receives when every field is refreshed
  long migrations = 0;            ///< migrate() calls so far
  long exchanges = 0;             ///< share() calls of one array so far (each one MPI_Alltoallv)
  double bytes_sent = 0.0;        ///< what they sent from this rank so far
};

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

/// Starts MPI (under a launcher, or as a single process) once per process, with hypre, and
/// finalises both at exit.
void start_mpi();

template <int D>
class DistributedParticles {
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
  /// The same for one per-slot array of the store's length (a model's own field). Collective.
  template <class T>
  void share(std::vector<T>& field) const {
    share(field.data());
  }
  /// The same for a per-slot array given by its first element.
  template <class T>
  void share(T* field) const {
    std::vector<T> out(sent_.size());
    for (std::size_t k = 0; k < sent_.size(); ++k)
      out[k] = field[sent_[k]];
    exchange_values(comm_, out.data(), send_count_, field + owned_, recv_count_);
    ++halo_.exchanges;
    halo_.bytes_sent += static_cast<double>(sizeof(T) * sent_.size());
  }

  std::size_t owned() const { return owned_; }
  /// The global number of slot i (owned or ghost): the owned particles of rank r are numbered
  /// consecutively from its first number, rank after rank (first_numbers()).
  long global_number(std::size_t i) const {
    return i < owned_ ? first_ + static_cast<long>(i) : ghost_global_[i - owned_];
  }
  long total() const { return total_; } ///< particles over all ranks
  HaloStats halo() const { return halo_; }
  MPI_Comm comm() const { return comm_; }
  int rank() const { return decomposition_.rank(); }
  int size() const { return decomposition_.size(); }

  double max(double local) const { return reduce(local, MPI_MAX); }
  double sum(double local) const { return reduce(local, MPI_SUM); }
  long sum(long local) const;
  bool any(bool local) const;
  /// Each entry summed over the ranks (every rank the same values). Collective.
  void sum_in_place(std::vector<double>& values) const;
  /// The text of the lowest rank whose `local` is not empty (empty where none is). Collective.
  std::string first_text(const std::string& local) const;

private:
  double reduce(double local, MPI_Op op) const;

  MPI_Comm comm_;
  double width_, skin_;
  Decomposition<D> decomposition_;
  bool layered_ = false; ///< P holds a ghost layer after its owned slots (after a migrate())
  std::size_t owned_ = 0;
  long first_ = 0, total_ = 0;
  std::vector<std::uint32_t> sent_; ///< the owned slots sent, grouped by destination rank
  std::vector<int> send_count_, recv_count_;
  std::vector<long> ghost_global_;
  std::vector<Vec<D>> x_at_migration_; ///< the owned particles' positions at the last migrate()
  mutable HaloStats halo_;             ///< its counters count the const share()s too
};

} // namespace isph
