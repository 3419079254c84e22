#pragma once
/// \file decomposition.hpp
/// The particle store split over the ranks of an MPI communicator (the domain decomposition of
/// docs/parallel.md): Zoltan (Boman et al., the Zoltan 3 user's guide, Sandia) partitions the
/// particles by their positions and keeps its cuts, and MPI moves every field of the particles
/// that change rank. The ghost layer is each rank's copy of the other ranks' particles within a
/// given width (the kernel support plus the neighbour lists' skin) of its own.
#include "isph/core/exchange.hpp"
#include "isph/core/particles.hpp"
#include <memory>
#include <mpi.h>
#include <vector>

namespace isph {

/// Zoltan's geometric partitioners (LB_METHOD): recursive coordinate bisection, or the Hilbert
/// space-filling curve.
enum class PartitionMethod { RCB, HSFC };

/// What one partition() moved.
struct MigrationStats {
  long sent = 0;     ///< particles this rank gave away
  long received = 0; ///< particles this rank took over
  long owned = 0;    ///< particles this rank owns after it
  /// Largest owned count over the ranks divided by the mean (1 is a perfect balance).
  double imbalance = 1.0;
};

/// The ghost layer of a rank: copies of other ranks' particles, and the global number of each
/// (first_numbers()): its owner's first number plus its slot there.
template <int D>
struct GhostLayer {
  Particles<D> particles;
  std::vector<long> global;
  /// How it was sent, kept for Decomposition::refresh(): this rank's owned slots in the order
  /// they went out (by destination rank), the count to each rank and from each.
  std::vector<std::uint32_t> sent;
  std::vector<int> send_count, recv_count;
};

/// A domain decomposition of the particles over the ranks of `comm` (MPI must be initialised).
template <int D>
class Decomposition {
public:
  /// `imbalance_tolerance`: Zoltan's IMBALANCE_TOL, the largest owned count allowed over the mean.
  Decomposition(MPI_Comm comm, PartitionMethod method, double imbalance_tolerance = 1.05);
  ~Decomposition();
  Decomposition(const Decomposition&) = delete;
  Decomposition& operator=(const Decomposition&) = delete;

  /// Partitions the particles the ranks own (`owned`, each rank its own) by position and moves
  /// each one, with every field, to the rank whose region holds it; the cuts are kept for
  /// ranks_touching() and ghosts(). Collective. Particles keep their ids; a rank holds them by
  /// the rank they came from (exchange_particles). `weights` (one a particle, else null: all
  /// alike): what each particle costs, which the partition balances instead of the counts.
  MigrationStats partition(Particles<D>& owned, const std::vector<float>* weights = nullptr);

  /// The ranks whose regions (the last partition's) intersect the box [lo, hi], in ascending
  /// order, this rank's own included where it does.
  std::vector<int> ranks_touching(const Vec<D>& lo, const Vec<D>& hi) const;

  /// The ghost layer: copies of every particle of the other ranks that lies within `width` (per
  /// coordinate) of this rank's region, so that each owned particle finds among owned and ghosts
  /// every neighbour within `width`, with their global numbers (first_numbers()). Collective;
  /// ordered by owning rank, then by its slot there.
  GhostLayer<D> ghosts(const Particles<D>& owned, double width) const;

  /// Sends the owners' current values of every field to the ghosts of `layer`, along the plan it
  /// was made by (the same particles to the same ranks, in the same order): after a phase of the
  /// step has changed the owned particles, before the next one reads their neighbours. The owned
  /// store must be the one the layer was made from (same slots). Collective.
  void refresh(const Particles<D>& owned, GhostLayer<D>& layer) const;

  int rank() const { return rank_; }
  int size() const { return size_; }

private:
  struct Zoltan;
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  std::unique_ptr<Zoltan> zoltan_;
};

/// Moves particles between ranks: particle k of `P` goes to rank dest[k] (dest[k] may be this
/// rank); every field travels. Returns the store this rank holds afterwards: the particles from
/// rank 0, 1, ... (itself included) in their order there. Collective over `comm`.
template <int D>
Particles<D> exchange_particles(MPI_Comm comm, const Particles<D>& P, const std::vector<int>& dest);

} // namespace isph
