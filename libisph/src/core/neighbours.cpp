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

/// Spreads the low 21 bits of v so that two zero bits follow each (3D) or one (2D).
std::uint64_t spread_bits(std::uint64_t v, int dims) {
  std::uint64_t r = 0;
  const int bits = dims == 2 ? 32 : 21;
  for (int b = 0; b < bits; ++b)
    r |= ((v >> b) & 1ULL) << (b * dims);
  return r;
}

} // namespace

template <int D>
void NeighbourList<D>::build(const std::vector<Vec<D>>& x, const Domain<D>& domain, double radius) {
  build_lists(x, domain, radius, nullptr, nullptr);
}

template <int D>
void NeighbourList<D>::build(const std::vector<Vec<D>>& x, const Domain<D>& domain,
                             const Kernel& kernel, const std::vector<std::uint8_t>* boundary) {
  build_lists(x, domain, kernel.support(), &kernel, boundary);
}

template <int D>
void NeighbourList<D>::build_lists(const std::vector<Vec<D>>& x, const Domain<D>& domain,
                                   double radius, const Kernel* kernel,
                                   const std::vector<std::uint8_t>* boundary) {
  const std::size_t n = x.size();
  const CellGrid<D> grid(domain, radius);
  const std::size_t ncells = grid.cells();

  // Counting sort of the particles by cell.
  std::vector<std::size_t> cell_of(n);
  std::vector<std::size_t> start(ncells + 1, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    cell_of[i] = grid.flat(grid.coords(x[i]));
  for (std::size_t i = 0; i < n; ++i)
    ++start[cell_of[i] + 1];
  for (std::size_t c = 0; c < ncells; ++c)
    start[c + 1] += start[c];
  std::vector<std::uint32_t> sorted(n);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      sorted[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
  // The positions in cell order, so that a scan over a cell range reads them contiguously.
  std::vector<Vec<D>> in_cells(n);
#pragma omp parallel for schedule(static)
  for (std::size_t q = 0; q < n; ++q)
    in_cells[q] = x[sorted[q]];

  const double r2 = radius * radius;
  std::array<long, D> stencil_lo{}, stencil_n{};
  for (int a = 0; a < D; ++a) {
    // With fewer than three cells along a periodic axis the wrapped stencil would visit a cell
    // twice; visiting each cell once is enough because the cell is then the whole axis.
    stencil_lo[a] = grid.n[a] >= 3 || !domain.periodic[a] ? -1 : 0;
    stencil_n[a] = grid.n[a] >= 3 || !domain.periodic[a] ? 3 : grid.n[a];
  }

  offset_.assign(n + 1, 0);
  const int threads = omp_get_max_threads();
  chunk_.resize(threads);
#pragma omp parallel num_threads(threads)
  {
    // The list grows in a vector of this thread's own (its size and end pointer on this thread's
    // stack, not beside the other threads' in chunk_, where every push_back shared a cache line),
    // whose storage is kept in chunk_ between builds.
    std::vector<std::uint32_t> local;
    local.swap(chunk_[omp_get_thread_num()]);
    local.clear();
    std::size_t first_i = n, last_i = 0; // this thread's block of particles (static schedule)
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      first_i = std::min(first_i, i);
      last_i = i + 1;
      const auto ci = grid.coords(x[i]);
      const std::size_t first = local.size();
      // Written without a branch on the distance (a third of the candidates are kept, and the
      // mispredicted branch was most of the search's time).
      const bool fixed_i = boundary && (*boundary)[i] == 1;
      const auto scan = [&](std::size_t cell_lo, std::size_t cell_hi) {
        const std::size_t q0 = start[cell_lo], q1 = start[cell_hi + 1];
        std::size_t kept = local.size();
        local.resize(kept + (q1 - q0));
        for (std::size_t q = q0; q < q1; ++q) {
          local[kept] = sorted[q];
          kept += (sorted[q] != i) & !(fixed_i && (*boundary)[sorted[q]] == 1) &
                  (domain.separation(x[i], in_cells[q]).squaredNorm() < r2);
        }
        local.resize(kept);
      };
      // The stencil's cells along axis 0 are consecutive in the flat numbering: one range of the
      // cell-sorted particles each (two where a periodic axis 0 wraps), for every cell of the
      // stencil across the other axes.
      int across = 1;
      for (int a = 1; a < D; ++a)
        across *= static_cast<int>(stencil_n[a]);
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
        const long n0 = grid.n[0];
        if (stencil_n[0] < 3) {
          scan(flat_at(0), flat_at(n0 - 1));
        } else if (!domain.periodic[0] || (ci[0] >= 1 && ci[0] + 1 < n0)) {
          scan(flat_at(std::max(0L, ci[0] - 1)), flat_at(std::min(n0 - 1, ci[0] + 1)));
        } else if (ci[0] == 0) {
          scan(flat_at(0), flat_at(1));
          scan(flat_at(n0 - 1), flat_at(n0 - 1));
        } else {
          scan(flat_at(ci[0] - 1), flat_at(n0 - 1));
          scan(flat_at(0), flat_at(0));
        }
      }
      std::sort(local.begin() + static_cast<long>(first), local.end());
      offset_[i + 1] = local.size() - first;
    }
#pragma omp single
    {
      for (std::size_t i = 0; i < n; ++i)
        offset_[i + 1] += offset_[i];
      j_.resize(offset_[n]);
      const std::size_t pairs = kernel ? offset_[n] : 0;
      r_.resize(pairs);
      w_.resize(pairs);
      f_.resize(pairs);
    }
    // Each thread moves its own block into place and evaluates the kernel on its pairs.
    if (first_i < last_i) {
      std::copy(local.begin(), local.end(), j_.begin() + static_cast<long>(offset_[first_i]));
      if (kernel)
        for (std::size_t i = first_i; i < last_i; ++i)
          for (std::size_t k = offset_[i]; k < offset_[i + 1]; ++k) {
            const double r = domain.separation(x[i], x[j_[k]]).norm();
            r_[k] = r;
            w_[k] = kernel->W(r);
            f_[k] = kernel->dW_over_r(r);
          }
    }
    local.swap(chunk_[omp_get_thread_num()]);
  }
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

template class NeighbourList<2>;
template class NeighbourList<3>;

} // namespace isph
