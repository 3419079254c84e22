#include "isph/core/neighbours.hpp"
#include <algorithm>
#include <array>
#include <cmath>
#include <omp.h>

namespace isph {

namespace {

/// The cell grid over the domain: cells at least `cell` wide along every axis.
template <int D>
struct CellGrid {
  std::array<long, D> n{};
  Vec<D> width;
  Vec<D> lo;

  CellGrid(const Domain<D>& domain, double cell) : lo(domain.lo) {
    for (int a = 0; a < D; ++a) {
      const double L = domain.hi[a] - domain.lo[a];
      n[a] = std::max(1L, static_cast<long>(std::floor(L / cell)));
      width[a] = L / static_cast<double>(n[a]);
    }
  }

  std::array<long, D> coords(const Vec<D>& x) const {
    std::array<long, D> c{};
    for (int a = 0; a < D; ++a)
      c[a] = std::clamp(static_cast<long>(std::floor((x[a] - lo[a]) / width[a])), 0L, n[a] - 1);
    return c;
  }

  std::size_t flat(const std::array<long, D>& c) const {
    std::size_t k = 0;
    for (int a = D - 1; a >= 0; --a)
      k = k * static_cast<std::size_t>(n[a]) + c[a];
    return k;
  }

  std::size_t cells() const {
    std::size_t k = 1;
    for (int a = 0; a < D; ++a)
      k *= static_cast<std::size_t>(n[a]);
    return k;
  }
};

/// Cells a search radius spans. Cells of the radius (a stencil of 3 along each axis) measured
/// fastest: half-radius cells scan fewer candidates (56 for the quintic's 28 neighbours in 2D
/// instead of 81) but in more, shorter ranges, and made the 2D build 10 % and the 3D 40 % slower.
constexpr long kCellsPerRadius = 1;

/// Spreads the low 21 bits of v so that two zero bits follow each (3D) or one (2D).
std::uint64_t spread_bits(std::uint64_t v, int dims) {
  std::uint64_t r = 0;
  const int bits = dims == 2 ? 32 : 21;
  for (int b = 0; b < bits; ++b)
    r |= ((v >> b) & 1ULL) << (b * dims);
  return r;
}

/// Indices 0..n-1 sorted stably by key into `sorted`, and where each key's run starts into `start`
/// (nkeys + 1 entries): a counting sort whose counts, prefix sums and scatter are split over the
/// threads. `count` is its work space.
void counting_sort(const std::vector<std::uint32_t>& key, std::size_t nkeys, int threads,
                   std::vector<std::uint32_t>& sorted, std::vector<std::size_t>& start,
                   std::vector<std::size_t>& count) {
  const std::size_t n = key.size();
  sorted.resize(n);
  start.resize(nkeys + 1);
  // count[t][k]: how many of thread t's block have key k, then where the first of them goes.
  count.assign(static_cast<std::size_t>(threads) * nkeys, 0);
  std::vector<std::size_t> block_base(threads + 1, 0);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const std::size_t i0 = n * t / threads, i1 = n * (t + 1) / threads;
    std::size_t* mine = count.data() + t * nkeys;
    for (std::size_t i = i0; i < i1; ++i)
      ++mine[key[i]];
#pragma omp barrier
    // In the order (key, thread): each thread sums a block of keys, the blocks are scanned, then
    // each thread turns its keys' counts into positions.
    const std::size_t k0 = nkeys * t / threads, k1 = nkeys * (t + 1) / threads;
    std::size_t sum = 0;
    for (std::size_t k = k0; k < k1; ++k)
      for (int u = 0; u < threads; ++u)
        sum += count[u * nkeys + k];
    block_base[t + 1] = sum;
#pragma omp barrier
#pragma omp single
    for (int u = 0; u < threads; ++u)
      block_base[u + 1] += block_base[u];
    std::size_t at = block_base[t];
    for (std::size_t k = k0; k < k1; ++k) {
      start[k] = at;
      for (int u = 0; u < threads; ++u) {
        const std::size_t c = count[u * nkeys + k];
        count[u * nkeys + k] = at;
        at += c;
      }
    }
#pragma omp barrier
    for (std::size_t i = i0; i < i1; ++i)
      sorted[mine[key[i]]++] = static_cast<std::uint32_t>(i);
  }
  start[nkeys] = n;
}

} // namespace

template <int D>
void NeighbourList<D>::build(const std::vector<Vec<D>>& x, const Domain<D>& domain, double radius) {
  build_lists(x, domain, radius, nullptr, nullptr, x.size());
}

template <int D>
void NeighbourList<D>::build(const std::vector<Vec<D>>& x, const Domain<D>& domain,
                             const Kernel& kernel, const std::vector<std::uint8_t>* boundary,
                             std::size_t active) {
  build_lists(x, domain, kernel.support(), &kernel, boundary, std::min(active, x.size()));
}

template <int D>
void NeighbourList<D>::build_lists(const std::vector<Vec<D>>& x, const Domain<D>& domain,
                                   double radius, const Kernel* kernel,
                                   const std::vector<std::uint8_t>* boundary, std::size_t active) {
  const std::size_t n = x.size();
  const CellGrid<D> grid(domain, radius / kCellsPerRadius);
  // The blocks below are one a thread of a team of exactly this size (one inside a parallel
  // region).
  const int threads = omp_in_parallel() ? 1 : omp_get_max_threads();
  const auto fixed = [&](std::size_t i) { return boundary && (*boundary)[i] == 1; };

  // The particles sorted by cell, within each cell the moving ones (fluid, free bodies) first, so
  // that a fixed particle, which pairs with moving ones only, scans only them. A key a half-cell.
  // Work arrays are kept between builds (fresh pages each step were a tenth of the 3D step).
  Scratch& w = scratch_;
  w.key.resize(active);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < active; ++i)
    w.key[i] = static_cast<std::uint32_t>(2 * grid.flat(grid.coords(x[i])) + fixed(i));
  counting_sort(w.key, 2 * grid.cells(), threads, w.sorted, w.start, w.count);
  const std::vector<std::uint32_t>& sorted = w.sorted;
  const std::vector<std::size_t>& start = w.start;
  // The positions in cell order, so that a scan over a cell range reads them contiguously.
  std::vector<Vec<D>>& in_cells = w.in_cells;
  in_cells.resize(active);
#pragma omp parallel for schedule(static)
  for (std::size_t q = 0; q < active; ++q)
    in_cells[q] = x[sorted[q]];

  const double r2 = radius * radius;
  const bool periodic =
      std::find(domain.periodic.begin(), domain.periodic.end(), true) != domain.periodic.end();
  std::array<long, D> stencil_lo{}, stencil_n{};
  for (int a = 0; a < D; ++a) {
    // With fewer cells along a periodic axis than the stencil spans, the wrapped stencil would
    // visit a cell twice; visiting each cell once is enough because the stencil is then the axis.
    const bool whole = domain.periodic[a] && grid.n[a] < 2 * kCellsPerRadius + 1;
    stencil_lo[a] = whole ? 0 : -kCellsPerRadius;
    stencil_n[a] = whole ? grid.n[a] : 2 * kCellsPerRadius + 1;
  }
  int across = 1;
  for (int a = 1; a < D; ++a)
    across *= static_cast<int>(stencil_n[a]);

  // Each thread's block of particles, of about equal pairs in the last build's lists (a fluid
  // particle has several times a wall's), or of equal counts.
  std::vector<std::size_t> bound(threads + 1, active);
  const bool known = active_ == active && offset_.size() == n + 1 && offset_[active] > 0;
  for (int t = 0; t < threads; ++t)
    bound[t] =
        known ? static_cast<std::size_t>(std::lower_bound(offset_.begin(), offset_.begin() + active,
                                                          offset_[active] * t / threads) -
                                         offset_.begin())
              : active * t / threads;
  offset_.assign(n + 1, 0);
  chunk_.resize(threads);
  std::vector<std::size_t> block_pairs(threads + 1, 0);
#pragma omp parallel num_threads(threads)
  {
    // Each thread lists its own block of particles into a vector of its own (its size and end
    // pointer on this thread's stack, not beside the other threads' in chunk_, where every resize
    // shared a cache line), whose storage is kept in chunk_ between builds; then moves them into
    // place.
    const int t = omp_get_thread_num();
    const std::size_t first_i = bound[t], last_i = bound[t + 1];
    std::vector<std::uint32_t> local;
    local.swap(chunk_[t]);
    local.clear();
    for (std::size_t i = first_i; i < last_i; ++i) {
      const auto ci = grid.coords(x[i]);
      const std::size_t first = local.size();
      const bool fixed_i = fixed(i);
      // Written without a branch on the distance (a third of the candidates are kept, and the
      // mispredicted branch was most of the search's time).
      const Vec<D> xi = x[i];
      const auto scan = [&](std::size_t q0, std::size_t q1) {
        std::size_t kept = local.size();
        local.resize(kept + (q1 - q0));
        std::uint32_t* out = local.data();
        const std::uint32_t self = static_cast<std::uint32_t>(i);
        if (periodic) {
          for (std::size_t q = q0; q < q1; ++q) {
            out[kept] = sorted[q];
            kept += (sorted[q] != self) & (domain.separation(xi, in_cells[q]).squaredNorm() < r2);
          }
        } else {
          for (std::size_t q = q0; q < q1; ++q) {
            out[kept] = sorted[q];
            kept += (sorted[q] != self) & ((xi - in_cells[q]).squaredNorm() < r2);
          }
        }
        local.resize(kept);
      };
      // Cells c_lo..c_hi along axis 0: one range of the sorted particles, or for a fixed particle
      // the moving half of each cell.
      const auto scan_cells = [&](std::size_t c_lo, std::size_t c_hi) {
        if (!fixed_i) return scan(start[2 * c_lo], start[2 * c_hi + 2]);
        for (std::size_t cell = c_lo; cell <= c_hi; ++cell)
          scan(start[2 * cell], start[2 * cell + 1]);
      };
      // The stencil's cells along axis 0 are consecutive in the flat numbering: one range each
      // (two where a periodic axis 0 wraps), for every cell of the stencil across the other axes.
      for (int k = 0; k < across; ++k) {
        int rest = k;
        bool inside = true;
        std::array<long, D> c{};
        for (int a = 1; a < D; ++a) {
          c[a] = ci[a] + stencil_lo[a] + rest % stencil_n[a];
          rest /= static_cast<int>(stencil_n[a]);
          if (c[a] < 0 || c[a] >= grid.n[a]) {
            if (!domain.periodic[a]) {
              inside = false;
              break;
            }
            c[a] = (c[a] + grid.n[a]) % grid.n[a];
          }
        }
        if (!inside) continue;
        const auto flat_at = [&](long c0) {
          c[0] = c0;
          return grid.flat(c);
        };
        const long n0 = grid.n[0], lo = ci[0] + stencil_lo[0], hi = lo + stencil_n[0] - 1;
        if (stencil_n[0] == n0) {
          scan_cells(flat_at(0), flat_at(n0 - 1));
        } else if (!domain.periodic[0] || (lo >= 0 && hi < n0)) {
          scan_cells(flat_at(std::max(0L, lo)), flat_at(std::min(n0 - 1, hi)));
        } else if (lo < 0) { // a periodic axis 0 wraps: two ranges
          scan_cells(flat_at(0), flat_at(hi));
          scan_cells(flat_at(lo + n0), flat_at(n0 - 1));
        } else {
          scan_cells(flat_at(lo), flat_at(n0 - 1));
          scan_cells(flat_at(0), flat_at(hi - n0));
        }
      }
      std::sort(local.begin() + static_cast<long>(first), local.end());
      offset_[i + 1] = local.size() - first;
    }
    block_pairs[t + 1] = local.size();
#pragma omp barrier
#pragma omp single
    {
      for (int b = 0; b < threads; ++b)
        block_pairs[b + 1] += block_pairs[b];
      j_.resize(block_pairs[threads]);
      const std::size_t pairs = kernel ? j_.size() : 0;
      r_.resize(pairs), w_.resize(pairs), f_.resize(pairs);
    }
    // Each thread's offsets from its block's first pair, its pairs and their kernel values.
    std::size_t k0 = block_pairs[t];
    for (std::size_t i = first_i; i < last_i; ++i)
      offset_[i + 1] = k0 += offset_[i + 1];
    std::copy(local.begin(), local.end(), j_.begin() + static_cast<long>(block_pairs[t]));
    // (offset_[first_i] is the thread before's to write: this block's pairs start at
    // block_pairs[t].)
    if (kernel)
      for (std::size_t i = first_i, k = block_pairs[t]; i < last_i; ++i)
        for (; k < offset_[i + 1]; ++k) {
          const double r = domain.separation(x[i], x[j_[k]]).norm();
          double weight, factor;
          kernel->values(r, weight, factor);
          r_[k] = static_cast<float>(r);
          w_[k] = static_cast<float>(weight);
          f_[k] = static_cast<float>(factor);
        }
    local.swap(chunk_[t]);
  }
  // Particles past `active` have no pairs.
  std::fill(offset_.begin() + static_cast<long>(active) + 1, offset_.end(), offset_[active]);
  active_ = active;
  x_at_build_ = x;
}

template <int D>
std::vector<std::uint32_t> NeighbourList<D>::morton_order(const std::vector<Vec<D>>& x,
                                                          const Domain<D>& domain, double cell) {
  const CellGrid<D> grid(domain, cell);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> key(x.size());
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto c = grid.coords(x[i]);
    std::uint64_t code = 0;
    for (int a = 0; a < D; ++a)
      code |= spread_bits(static_cast<std::uint64_t>(c[a]), D) << a;
    key[i] = {code, static_cast<std::uint32_t>(i)};
  }
  std::sort(key.begin(), key.end());
  std::vector<std::uint32_t> order(x.size());
  for (std::size_t k = 0; k < x.size(); ++k)
    order[k] = key[k].second;
  return order;
}

template <int D>
std::vector<std::uint8_t> NeighbourList<D>::none_within(const std::vector<Vec<D>>& x,
                                                        const std::vector<std::uint8_t>& marked,
                                                        const Domain<D>& domain, double distance) {
  const CellGrid<D> grid(domain, distance);
  std::vector<std::uint8_t> occupied(grid.cells(), 0);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (marked[i]) occupied[grid.flat(grid.coords(x[i]))] = 1;
  std::vector<std::uint8_t> none(x.size(), 1);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < x.size(); ++i) {
    const auto ci = grid.coords(x[i]);
    for (int k = 0; k < static_cast<int>(std::pow(3, D)) && none[i]; ++k) {
      std::array<long, D> c{};
      bool inside = true;
      for (int a = 0, rest = k; a < D; ++a, rest /= 3) {
        c[a] = ci[a] + rest % 3 - 1;
        if (domain.periodic[a]) c[a] = (c[a] + grid.n[a]) % grid.n[a];
        inside = inside && c[a] >= 0 && c[a] < grid.n[a];
      }
      if (inside && occupied[grid.flat(c)]) none[i] = 0;
    }
  }
  return none;
}

template class NeighbourList<2>;
template class NeighbourList<3>;

} // namespace isph
