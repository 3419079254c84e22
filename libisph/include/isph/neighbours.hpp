#pragma once
/// \file neighbours.hpp
/// Cell-linked-list neighbour search with Verlet skin and space-filling-curve reordering.
#include "isph/domain.hpp"
#include "isph/particles.hpp"
#include <cstdint>
#include <vector>

namespace isph {

/// Neighbour lists in compressed-row form: the candidates of particle i are
/// j[offset[i] .. offset[i+1]), sorted by index, i itself excluded. Candidates lie within
/// `radius` = kernel support + skin at build time, so the lists stay valid (every pair within the
/// support is listed) until some particle has moved by more than skin / 2.
template <int D>
class NeighbourList {
public:
  /// Builds the lists for positions x in the domain, with search radius `radius`.
  void build(const std::vector<Vec<D>>& x, const Domain<D>& domain, double radius);

  /// True when the lists no longer cover every pair within the support.
  bool stale(const std::vector<Vec<D>>& x, const Domain<D>& domain, double skin) const;

  /// Order of particles along a Morton (Z-order) curve of their cells; apply with
  /// Particles::permute, then rebuild.
  static std::vector<std::uint32_t> morton_order(const std::vector<Vec<D>>& x,
                                                 const Domain<D>& domain, double cell);

  /// The positions the lists were built from (a checkpoint rebuilds them from these).
  const std::vector<Vec<D>>& built_at() const { return x_at_build_; }

  const std::uint32_t* begin(std::size_t i) const { return j_.data() + offset_[i]; }
  const std::uint32_t* end(std::size_t i) const { return j_.data() + offset_[i + 1]; }
  std::size_t count(std::size_t i) const { return offset_[i + 1] - offset_[i]; }
  std::size_t total() const { return j_.size(); }
  std::size_t size() const { return offset_.empty() ? 0 : offset_.size() - 1; }

private:
  std::vector<std::size_t> offset_;
  std::vector<std::uint32_t> j_;
  std::vector<Vec<D>> x_at_build_;
};

} // namespace isph
