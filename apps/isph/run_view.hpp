#pragma once
/// \file run_view.hpp
/// What a run's outputs read of the simulation (frames, renders, probes, profiles, metrics): on
/// one rank the simulation's own store; over several MPI ranks a copy of every rank's owned
/// particles on rank 0, sorted by id, made by gather() (collective), with neighbour lists of its
/// own for the probes and the loads.
#include "isph/core/operators.hpp"
#include "isph/pressure/water_load.hpp"
#include "isph/scheme/simulation.hpp"
#include <numeric>

namespace app {

template <int D>
class RunView {
public:
  explicit RunView(isph::Simulation<D>& sim) : sim_(sim) {}

  /// Over several ranks: every rank's owned particles (and their soil concentration) to rank 0.
  /// Collective; nothing on one rank.
  void gather() {
    const auto* ranks = sim_.ranks();
    if (!ranks) return;
    const std::size_t owned = sim_.owned();
    std::vector<std::uint32_t> own(owned);
    std::iota(own.begin(), own.end(), 0u);
    const isph::Particles<D> mine = sim_.particles().gather(own);
    std::vector<double> concentration = sim_.soil_concentration();
    concentration.resize(owned);
    const int n = static_cast<int>(owned);
    std::vector<int> counts(ranks->size(), 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, ranks->comm());
    isph::Particles<D> all;
    isph::for_each_field_pair(all, mine,
                              [&](auto& to, const auto& from) { to = to_root(from, counts); });
    const std::vector<double> all_concentration = to_root(concentration, counts);
    if (ranks->rank() != 0) return;
    // By id: the same order whatever the rank count, the partition or the renumbering.
    std::vector<std::uint32_t> order(all.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return all.id[a] < all.id[b]; });
    all_ = all.gather(order);
    concentration_.resize(order.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      concentration_[k] = all_concentration[order[k]];
    lists_.build(all_.x, sim_.domain(), sim_.kernel());
  }

  const isph::Particles<D>& particles() const { return sim_.ranks() ? all_ : sim_.particles(); }
  double time() const { return sim_.time(); }
  long steps() const { return sim_.steps(); }
  const isph::SimulationConfig& config() const { return sim_.config(); }
  const isph::Domain<D>& domain() const { return sim_.domain(); }
  const isph::RigidBodies<D>& rigid_bodies() const { return sim_.rigid_bodies(); }
  std::vector<double> soil_concentration() const {
    return sim_.ranks() ? concentration_ : sim_.soil_concentration();
  }
  /// The SPH context of particles().
  isph::SphContext<D> context() {
    if (!sim_.ranks()) return sim_.context();
    return {all_, lists_, sim_.kernel(), sim_.domain(),
            isph::lattice_kernel_sum(sim_.kernel(), sim_.config().dx)};
  }
  isph::Vec<D> body_force(int body, bool water_only = false) {
    return sim_.ranks() ? isph::body_load(context(), body, water_only)
                        : sim_.body_force(body, water_only);
  }
  /// Whether this process writes the outputs (rank 0, or the one rank).
  bool writes() const { return !sim_.ranks() || sim_.ranks()->rank() == 0; }

private:
  /// This rank's values to rank 0, rank after rank (`counts` on rank 0: each rank's number).
  template <class T>
  std::vector<T> to_root(const std::vector<T>& mine, const std::vector<int>& counts) const {
    const auto* ranks = sim_.ranks();
    std::vector<int> bytes;
    const std::vector<int> at = isph::byte_blocks<T>(counts, bytes);
    std::vector<T> out(ranks->rank() == 0 ? (at.back() + bytes.back()) / sizeof(T) : 0);
    MPI_Gatherv(mine.data(), static_cast<int>(mine.size() * sizeof(T)), MPI_BYTE, out.data(),
                bytes.data(), at.data(), MPI_BYTE, 0, ranks->comm());
    return out;
  }

  isph::Simulation<D>& sim_;
  isph::Particles<D> all_;
  std::vector<double> concentration_;
  isph::NeighbourList<D> lists_;
};

} // namespace app
