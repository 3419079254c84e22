#pragma once
/// \file ordered_sum.hpp
/// Sums over particles whose rounding does not depend on the thread count, so that a run gives
/// the same bits on any number of threads (docs/usage.md, "Checkpoints and restart").
#include <algorithm>
#include <cstddef>
#include <vector>

namespace isph {

/// zero + sum_{i < n} term(i), the terms in blocks of 1024 consecutive ones, each block summed in
/// order (the blocks in parallel), then the blocks' sums in order: the same additions in the same
/// order on any thread count. T: a number or an Eigen vector (several sums in one pass).
template <class T, class F>
T ordered_sum(std::size_t n, const T& zero, F&& term) {
  constexpr std::size_t block = 1024;
  const std::size_t blocks = (n + block - 1) / block;
  std::vector<T> part(blocks, zero);
#pragma omp parallel for schedule(static)
  for (std::size_t b = 0; b < blocks; ++b) {
    T s = zero;
    for (std::size_t i = b * block; i < std::min(n, (b + 1) * block); ++i)
      s += term(i);
    part[b] = s;
  }
  T total = zero;
  for (const T& s : part)
    total += s;
  return total;
}

} // namespace isph
