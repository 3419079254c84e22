#pragma once
/// \file run_view.hpp
/// What a run's outputs read of the simulation (frames, renders, probes, profiles, metrics): on
/// one rank the simulation's own store; over several MPI ranks a copy of every rank's owned
/// particles on rank 0, sorted by id, made by gather() (collective), with neighbour lists of its
/// own for the probes and the loads.
#include "isph/core/operators.hpp"
#include "isph/pressure/water_load.hpp"
#include "isph/scheme/simulation.hpp"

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
    std::vector<double> concentration = sim_.soil_concentration();
    // By id: the same order whatever the rank count, the partition or the renumbering.
    all_ = isph::on_root(ranks->comm(), sim_.particles(), sim_.owned(), &concentration);
    if (ranks->rank() != 0) return;
    concentration_ = std::move(concentration);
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
  isph::Simulation<D>& sim_;
  isph::Particles<D> all_;
  std::vector<double> concentration_;
  isph::NeighbourList<D> lists_;
};

} // namespace app
