#pragma once
/// \file lattice_case.hpp
/// A case seeded on the particle lattice (geom/lattice.hpp) from regions: boxes of water, soil,
/// wall or structure, containers, and nodes a caller computed (a mesh's, in apps/scene). The
/// physics tests and programs on the installed library build their cases with it; the scene
/// reader seeds through it.
#include "geom/lattice.hpp"
#include "isph/core/config.hpp"
#include "isph/core/particles.hpp"
#include "isph/core/seeding.hpp"
#include <vector>

namespace isph {

/// A seeded case: the configuration (with its domain) and the particles.
template <int D>
struct SeededCase {
  SimulationConfig config;
  Particles<D> particles;
};

/// Builds a case region by region; the nodes of boxes and containers are laid when the case is
/// built, so that config() may be set before or after. Each region's particles carry its index (the
/// order added) as their body. Regions take lattice nodes in the order structures, walls, soil,
/// water (within one class, the order added) and a node once, so that neighbouring regions tile
/// without overlaps.
template <int D>
class LatticeCase {
public:
  /// A case at spacing dx under standard gravity along the last axis; config() takes the rest.
  explicit LatticeCase(double dx);
  /// A case of `config` (its dx, materials and gravity are what the regions are seeded with).
  explicit LatticeCase(SimulationConfig config) : config_(std::move(config)) {}

  SimulationConfig& config() { return config_; }

  /// The region `region` over `nodes`, its particles starting at `velocity`; returns its body.
  /// The nodes `inside` hold no particle, and no later region takes them: the solid beyond a
  /// wall's layers, which water seeded over it must leave empty.
  int region(Region region, std::vector<geom::Point> nodes, const Vec<D>& velocity = Vec<D>::Zero(),
             std::vector<geom::Point> inside = {});
  /// The lattice nodes of `box` as a region.
  int box(Region region, const geom::Box& box, const Vec<D>& velocity = Vec<D>::Zero());
  /// Walls around the inside `inner`, wall_layers() thick, open on the side gravity points away
  /// from when `open_top`.
  int container(const geom::Box& inner, bool open_top = true);
  /// A structure over `box` free to move (rigid.hpp), starting at `velocity`.
  int free_structure(const geom::Box& box, const Vec<D>& velocity = Vec<D>::Zero());
  /// The domain [lo, hi]; without one, the case runs in set_default_domain's around its particles.
  void domain(const std::array<double, 3>& lo, const std::array<double, 3>& hi);

  /// The configuration and the particles. Throws ConfigError ("bodies") when the regions hold no
  /// particle, ("domain") when one lies outside the domain.
  SeededCase<D> build() const;

private:
  /// A region as added: its nodes, or the box or container whose nodes build() computes (with
  /// the configuration's final dx, kernel and gravity).
  struct Pending {
    Region region;
    Vec<D> velocity;
    std::vector<geom::Point> nodes;
    std::vector<geom::Point> inside;
    enum class Shape { Nodes, Box, Container } shape = Shape::Nodes;
    geom::Box box{};
    bool open_top = true;
  };
  /// The nodes of a box or a container region r, laid with c's dx, kernel and gravity.
  std::vector<geom::Point> laid_nodes(const Pending& r, const SimulationConfig& c) const;
  /// Appends a region; returns its body.
  int add(Pending region);
  SimulationConfig config_;
  std::vector<Pending> regions_;
  bool domain_given_ = false;
};

} // namespace isph
