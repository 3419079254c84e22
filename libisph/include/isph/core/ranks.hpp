#pragma once
/// \file ranks.hpp
/// The ranks a run is spread over, as a model sees them (docs/parallel.md): a rank's store holds
/// the particles it owns, slots [0, owned()), then its ghosts, copies of other ranks' particles
/// within the kernel support. A model computes on the whole store as on one rank, share()s a field
/// to bring the owners' values into the ghosts, and reduces over the ranks. The models are handed
/// a Ranks (null on one rank); the partition behind it is parallel/'s (DistributedParticles).
#include "isph/core/exchange.hpp"
#include <mpi.h>
#include <string>
#include <vector>

namespace isph {

/// What a rank's ghost layer costs a refresh of every field (the halo of docs/performance.md).
struct HaloStats {
  long ghosts = 0;                ///< particles this rank holds as ghosts
  long sent = 0;                  ///< copies of its particles it sends to other ranks' layers
  int neighbours = 0;             ///< ranks it receives ghosts from
  double bytes_per_refresh = 0.0; ///< what it receives when every field is refreshed
  long migrations = 0;            ///< migrations so far
  long exchanges = 0;             ///< share() calls of one array so far (each one MPI_Alltoallv)
  double bytes_sent = 0.0;        ///< what they sent from this rank so far
};

class Ranks {
public:
  explicit Ranks(MPI_Comm comm);

  /// Writes the owners' values of a per-slot array of the store's length into its ghosts.
  /// Collective.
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
  int rank() const { return rank_; }
  int size() const { return size_; }

  double max(double local) const { return reduce(local, MPI_MAX); }
  double sum(double local) const { return reduce(local, MPI_SUM); }
  long sum(long local) const;
  bool any(bool local) const;
  /// Each entry summed over the ranks (every rank the same values). Collective.
  void sum_in_place(std::vector<double>& values) const;
  /// The text of the lowest rank whose `local` is not empty (empty where none is). Collective.
  std::string first_text(const std::string& local) const;

protected:
  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  std::size_t owned_ = 0;
  long first_ = 0, total_ = 0;
  std::vector<std::uint32_t> sent_; ///< the owned slots sent, grouped by destination rank
  std::vector<int> send_count_, recv_count_;
  std::vector<long> ghost_global_;
  mutable HaloStats halo_; ///< its counters count the const share()s too

private:
  double reduce(double local, MPI_Op op) const;
};

} // namespace isph
