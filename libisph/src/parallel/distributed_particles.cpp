#include "isph/parallel/distributed_particles.hpp"
#include <algorithm>
#include <numeric>

namespace isph {

template <int D>
DistributedParticles<D>::DistributedParticles(MPI_Comm comm, double support, double skin,
                                              PartitionMethod method)
    : Ranks(comm), width_(support + skin), skin_(skin), decomposition_(comm, method) {}

template <int D>
void DistributedParticles<D>::keep_owned(Particles<D>& P, const std::vector<std::uint32_t>& keep) {
  P = P.gather(keep); // the slots are owned ones: the ghosts go with the rest
  owned_ = P.size();
  layered_ = false;
}

template <int D>
MigrationStats DistributedParticles<D>::migrate(Particles<D>& P,
                                                const std::function<void(Particles<D>&)>& reorder,
                                                const std::function<float(Phase)>& cost) {
  if (layered_) P.for_each_field([&](auto& field) { field.resize(owned_); }); // the ghosts go
  std::vector<float> weights;
  if (cost)
    for (const Phase ph : P.phase)
      weights.push_back(cost(ph));
  const MigrationStats st = decomposition_.partition(P, cost ? &weights : nullptr);
  if (reorder) reorder(P);
  GhostLayer<D> layer = decomposition_.ghosts(P, width_);
  owned_ = P.size();
  const std::vector<long> first = first_numbers(comm_, static_cast<long>(owned_));
  first_ = first[rank()];
  total_ = sum(static_cast<long>(owned_));
  x_at_migration_ = P.x;
  sent_ = std::move(layer.sent);
  send_count_ = std::move(layer.send_count);
  recv_count_ = std::move(layer.recv_count);
  ghost_global_ = std::move(layer.global);
  P.append(layer.particles);
  layered_ = true;
  halo_.ghosts = static_cast<long>(ghost_global_.size());
  halo_.sent = static_cast<long>(sent_.size());
  halo_.neighbours = 0;
  for (const int c : recv_count_)
    halo_.neighbours += c > 0;
  double bytes = 0.0;
  P.for_each_field([&](const auto& field) { bytes += sizeof(field[0]); });
  halo_.bytes_per_refresh = bytes * static_cast<double>(halo_.ghosts);
  ++halo_.migrations;
  return st;
}

template <int D>
bool DistributedParticles<D>::migration_due(const Particles<D>& P) const {
  double moved = 0.0;
  for (std::size_t i = 0; i < owned_; ++i)
    moved = std::max(moved, (P.x[i] - x_at_migration_[i]).template lpNorm<Eigen::Infinity>());
  return any(moved > 0.5 * skin_);
}

template <int D>
void DistributedParticles<D>::share(Particles<D>& P) const {
  P.for_each_field([&](auto& field) { share(field); });
}

template <int D>
Particles<D> everyones(MPI_Comm comm, const Particles<D>& mine) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  // Every rank sends its particles to every rank.
  std::vector<std::uint32_t> slots;
  std::vector<int> send_count(ranks, static_cast<int>(mine.size()));
  for (int r = 0; r < ranks; ++r)
    for (std::size_t i = 0; i < mine.size(); ++i)
      slots.push_back(static_cast<std::uint32_t>(i));
  const Particles<D> out = mine.gather(slots);
  const std::vector<int> recv_count = receive_counts(comm, send_count);
  Particles<D> all;
  for_each_field_pair(all, out, [&](auto& to, const auto& from) {
    to = exchange_field(comm, from, send_count, recv_count);
  });
  return all.gather(id_order(all.id));
}

std::vector<std::uint32_t> id_order(const std::vector<std::uint32_t>& ids) {
  std::vector<std::uint32_t> order(ids.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](std::uint32_t a, std::uint32_t b) { return ids[a] < ids[b]; });
  return order;
}

template Particles<2> everyones<2>(MPI_Comm, const Particles<2>&);
template Particles<3> everyones<3>(MPI_Comm, const Particles<3>&);
template class DistributedParticles<2>;
template class DistributedParticles<3>;

} // namespace isph
