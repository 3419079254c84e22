#include "isph/core/particles.hpp"

namespace isph {

namespace {
template <class T>
void apply(std::vector<T>& field, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(field.size());
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < order.size(); ++k)
    out[k] = field[order[k]];
  field.swap(out);
}
} // namespace

template <int D>
void Particles<D>::permute(const std::vector<std::uint32_t>& order) {
  for_each_field([&](auto& field) { apply(field, order); });
}

template struct Particles<2>;
template struct Particles<3>;

} // namespace isph
