#pragma once
/// \file neighbours.hpp
/// Cell-linked-list neighbour search, the pairs' kernel values, and space-filling-curve
/// reordering.
#include "isph/core/domain.hpp"
#include "isph/core/kernel.hpp"
#include "isph/core/particles.hpp"
#include <cstdint>
#include <vector>

namespace isph {

/// Neighbour lists in compressed-row form: the neighbours of particle i are
/// j[offset[i] .. offset[i+1]), sorted by index, i itself excluded, every j closer than the
/// radius at the positions of the build. Built with a kernel, the lists hold the pairs within its
/// support together with |r_ij|, W_ij and dW/dr / r, computed once for every operator of a step.
template <int D>
class NeighbourList {
public:
  /// Builds the lists for positions x in the domain, with search radius `radius`.
  void build(const std::vector<Vec<D>>& x, const Domain<D>& domain, double radius);
  /// Builds the lists of the pairs within the kernel's support, with their kernel values. With
  /// `boundary` (one entry a particle), pairs of two particles marked 1 are left out: no operator
  /// reads a pair of fixed boundary particles (0: fluid, 2: a boundary that needs its boundary
  /// pairs, a free body's contact). Particles from `active` on have no pairs and are nobody's
  /// neighbour (dormant walls, far from any fluid: Simulation).
  void build(const std::vector<Vec<D>>& x, const Domain<D>& domain, const Kernel& kernel,
             const std::vector<std::uint8_t>* boundary = nullptr,
             std::size_t active = static_cast<std::size_t>(-1));

  /// Whether the lists were built at exactly the positions x.
  bool current(const std::vector<Vec<D>>& x) const { return x == x_at_build_; }

  /// Order of particles along a Morton (Z-order) curve of their cells; apply with
  /// Particles::permute, then rebuild.
  static std::vector<std::uint32_t> morton_order(const std::vector<Vec<D>>& x,
                                                 const Domain<D>& domain, double cell);

  /// For each particle, whether no particle marked in `marked` lies within `distance` of it (a
  /// conservative test: "false" may also mean one lies within 2 distance, in a neighbouring cell
  /// of a grid of cells at least `distance` wide).
  static std::vector<std::uint8_t> none_within(const std::vector<Vec<D>>& x,
                                               const std::vector<std::uint8_t>& marked,
                                               const Domain<D>& domain, double distance);

  /// The particles with lists, the first ones (the others have no pairs).
  std::size_t active() const { return active_; }

  /// The positions the lists were built from (a checkpoint rebuilds them from these).
  const std::vector<Vec<D>>& built_at() const { return x_at_build_; }

  const std::uint32_t* begin(std::size_t i) const { return j_.data() + offset_[i]; }
  const std::uint32_t* end(std::size_t i) const { return j_.data() + offset_[i + 1]; }
  std::size_t count(std::size_t i) const { return offset_[i + 1] - offset_[i]; }
  /// The k-th listed pair's |r_ij|, W_ij and dW/dr / r (k from offset(i); kernel builds only),
  /// evaluated in double and held in single precision (to 6e-8 relative; the sums over pairs are
  /// in double): the lists are most of a 3D run's memory and of the neighbour pass's writes.
  std::size_t offset(std::size_t i) const { return offset_[i]; }
  std::uint32_t neighbour(std::size_t k) const { return j_[k]; }
  double distance(std::size_t k) const { return r_[k]; }
  double weight(std::size_t k) const { return w_[k]; }
  double gradient_factor(std::size_t k) const { return f_[k]; }
  std::size_t total() const { return j_.size(); }
  std::size_t size() const { return offset_.empty() ? 0 : offset_.size() - 1; }

private:
  void build_lists(const std::vector<Vec<D>>& x, const Domain<D>& domain, double radius,
                   const Kernel* kernel, const std::vector<std::uint8_t>* boundary,
                   std::size_t active);

  std::vector<std::size_t> offset_;
  std::vector<std::uint32_t> j_;
  std::vector<float> r_, w_, f_;
  std::vector<Vec<D>> x_at_build_;
  std::size_t active_ = 0;
  std::vector<std::vector<std::uint32_t>> chunk_; ///< each thread's lists while building
  /// The cell sort's work arrays: keys (cell and fixed), the particles sorted, where each key's
  /// run starts, the per-thread counts, the positions in that order.
  struct Scratch {
    std::vector<std::uint32_t> key, sorted;
    std::vector<std::size_t> start, count;
    std::vector<Vec<D>> in_cells;
  } scratch_;
};

} // namespace isph
