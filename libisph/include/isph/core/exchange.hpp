#pragma once
/// \file exchange.hpp
/// Moving per-particle values between the ranks of a communicator: one MPI_Alltoallv of a field's
/// bytes, for the migration of particles and the refresh of ghost layers (docs/parallel.md).
#include <mpi.h>
#include <numeric>
#include <vector>

namespace isph {

/// The global numbering of the particles the ranks own: rank r's particles are numbered from
/// first[r], in slot order, rank after rank (the rows of a distributed system). Collective.
inline std::vector<long> first_numbers(MPI_Comm comm, long owned) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  std::vector<long> count(ranks), first(ranks, 0);
  MPI_Allgather(&owned, 1, MPI_LONG, count.data(), 1, MPI_LONG, comm);
  for (int r = 1; r < ranks; ++r)
    first[r] = first[r - 1] + count[r - 1];
  return first;
}

/// What each rank receives from each when this rank sends send_count[r] values to rank r.
/// Collective.
inline std::vector<int> receive_counts(MPI_Comm comm, const std::vector<int>& send_count) {
  std::vector<int> recv_count(send_count.size(), 0);
  MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, comm);
  return recv_count;
}

/// The bytes of count[r] values of type T for each rank r (into `bytes`) and where each rank's
/// block starts when they lie rank after rank (returned): the counts and displacements of MPI's
/// v-collectives over MPI_BYTE.
template <class T>
std::vector<int> byte_blocks(const std::vector<int>& count, std::vector<int>& bytes) {
  std::vector<int> at(count.size(), 0);
  bytes.resize(count.size());
  for (std::size_t r = 0; r < count.size(); ++r) {
    bytes[r] = count[r] * static_cast<int>(sizeof(T));
    if (r > 0) at[r] = at[r - 1] + bytes[r - 1];
  }
  return at;
}

/// Sends the values `out` rank by rank (send_count[r] consecutive ones to rank r) and writes those
/// received rank by rank (recv_count[r] from rank r) to `in`, which must have room for them. The
/// element type travels as bytes (MPI's int counts: below 2^31 bytes a field between two ranks).
/// Collective.
template <class T>
void exchange_values(MPI_Comm comm, const T* out, const std::vector<int>& send_count, T* in,
                     const std::vector<int>& recv_count) {
  std::vector<int> send_bytes, recv_bytes;
  const std::vector<int> send_at = byte_blocks<T>(send_count, send_bytes);
  const std::vector<int> recv_at = byte_blocks<T>(recv_count, recv_bytes);
  MPI_Alltoallv(out, send_bytes.data(), send_at.data(), MPI_BYTE, in, recv_bytes.data(),
                recv_at.data(), MPI_BYTE, comm);
}

/// exchange_values() into a new array of the values received.
template <class T>
std::vector<T> exchange_field(MPI_Comm comm, const std::vector<T>& field,
                              const std::vector<int>& send_count,
                              const std::vector<int>& recv_count) {
  std::vector<T> in(std::accumulate(recv_count.begin(), recv_count.end(), 0ul));
  exchange_values(comm, field.data(), send_count, in.data(), recv_count);
  return in;
}

} // namespace isph
