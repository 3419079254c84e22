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

  /// Over several ranks: every rank's owned particles to rank 0 (collective; nothing on one rank).
  void gather() {
    const auto* ranks = sim_.ranks();
    if (!ranks) return;
    const auto& P = sim_.particles();
    std::vector<std::uint32_t> own(sim_.owned());
    std::iota(own.begin(), own.end(), 0u);
    const isph::Particles<D> mine = P.gather(own);
    const int n = static_cast<int>(mine.size()), root = 0;
    std::vector<int> counts(ranks->size(), 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, root, ranks->comm());
    isph::Particles<D> all;
    isph::for_each_field_pair(all, mine, [&](auto& to, const auto& from) {
      using T = typename std::decay_t<decltype(from)>::value_type;
      std::vector<int> bytes(counts.size()), at(counts.size(), 0);
      for (std::size_t r = 0; r < counts.size(); ++r) {
        bytes[r] = counts[r] * static_cast<int>(sizeof(T));
        if (r > 0) at[r] = at[r - 1] + bytes[r - 1];
      }
      to.resize(ranks->rank() == root ? (at.back() + bytes.back()) / sizeof(T) : 0);
      MPI_Gatherv(from.data(), n * static_cast<int>(sizeof(T)), MPI_BYTE, to.data(), bytes.data(),
                  at.data(), MPI_BYTE, root, ranks->comm());
    });
    if (ranks->rank() != root) return;
    // By id: the same order whatever the rank count, the partition or the renumbering.
    std::vector<std::uint32_t> order(all.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(),
              [&](std::uint32_t a, std::uint32_t b) { return all.id[a] < all.id[b]; });
    all_ = all.gather(order);
    lists_.build(all_.x, sim_.domain(), sim_.kernel());
  }

  const isph::Particles<D>& particles() const { return sim_.ranks() ? all_ : sim_.particles(); }
  double time() const { return sim_.time(); }
  long steps() const { return sim_.steps(); }
  const isph::SimulationConfig& config() const { return sim_.config(); }
  const isph::Domain<D>& domain() const { return sim_.domain(); }
  const isph::RigidBodies<D>& rigid_bodies() const { return sim_.rigid_bodies(); }
  std::vector<double> soil_concentration() const {
    if (!sim_.ranks()) return sim_.soil_concentration();
    // Several ranks run no water-soil interface yet (Simulation refuses one): 1 in soil, else 0.
    std::vector<double> c(all_.size(), 0.0);
    for (std::size_t i = 0; i < all_.size(); ++i)
      c[i] = all_.phase[i] == isph::Phase::Soil || all_.phase[i] == isph::Phase::ElasticSoil;
    return c;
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
  isph::Simulation<D>& sim_;
  isph::Particles<D> all_;
  isph::NeighbourList<D> lists_;
};

} // namespace app
