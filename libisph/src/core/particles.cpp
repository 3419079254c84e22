#include "isph/core/particles.hpp"

namespace isph {

template <int D>
void Particles<D>::permute(const std::vector<std::uint32_t>& order) {
  *this = gather(order);
}

template <int D>
Particles<D> Particles<D>::gather(const std::vector<std::uint32_t>& slots) const {
  Particles<D> out;
  for_each_field_pair(out, *this, [&](auto& to, const auto& from) {
    to.resize(slots.size());
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < slots.size(); ++k)
      to[k] = from[slots[k]];
  });
  return out;
}

template <int D>
void Particles<D>::append(const Particles& other) {
  for_each_field_pair(*this, other, [](auto& to, const auto& from) {
    to.insert(to.end(), from.begin(), from.end());
  });
}

template struct Particles<2>;
template struct Particles<3>;

} // namespace isph
