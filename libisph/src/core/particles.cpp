#include "isph/core/particles.hpp"
#include <type_traits>

namespace isph {

template <int D>
void Particles<D>::permute(const std::vector<std::uint32_t>& order) {
  *this = gather(order);
}

template <int D>
Particles<D> Particles<D>::gather(const std::vector<std::uint32_t>& slots) const {
  Particles<D> out;
  // Field k of `out` from field k of this store (for_each_field's one order).
  int k = 0;
  out.for_each_field([&](auto& to) {
    int j = 0;
    for_each_field([&](const auto& from) {
      if constexpr (std::is_same_v<std::decay_t<decltype(from)>, std::decay_t<decltype(to)>>) {
        if (j == k) {
          to.resize(slots.size());
#pragma omp parallel for schedule(static)
          for (std::size_t s = 0; s < slots.size(); ++s)
            to[s] = from[slots[s]];
        }
      }
      ++j;
    });
    ++k;
  });
  return out;
}

template struct Particles<2>;
template struct Particles<3>;

} // namespace isph
