#include "isph/bodies/prescribed_bodies.hpp"
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace isph {

namespace {

/// The rotation by `angle` about the unit `axis` (2D: about z).
template <int D>
Mat<D> rotation(double angle, const std::array<double, 3>& axis) {
  if constexpr (D == 2) {
    Mat<D> R;
    R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
    return R;
  } else {
    const Eigen::Vector3d k = Eigen::Vector3d(axis[0], axis[1], axis[2]).normalized();
    return Eigen::AngleAxisd(angle, k).toRotationMatrix();
  }
}

/// omega x r for a rotation rate about the unit `axis` (2D: about z).
template <int D>
Vec<D> spin(double rate, const std::array<double, 3>& axis, const Vec<D>& r) {
  if constexpr (D == 2)
    return rate * Vec<D>(-r[1], r[0]);
  else
    return rate * Eigen::Vector3d(axis[0], axis[1], axis[2]).normalized().cross(r);
}

} // namespace

template <int D>
PrescribedBodies<D>::PrescribedBodies(const Particles<D>& P,
                                      const std::vector<PrescribedMotion>& motions) {
  for (const auto& m : motions) {
    Body b{m, {}, {}, Vec<D>::Constant(1e300), Vec<D>::Constant(-1e300)};
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.body[i] != m.body || is_fluid(P.phase[i])) continue;
      b.ids.push_back(P.id[i]);
      b.x0.push_back(P.x[i]);
      b.lo = b.lo.cwiseMin(P.x[i]);
      b.hi = b.hi.cwiseMax(P.x[i]);
    }
    bodies_.push_back(std::move(b));
  }
}

template <int D>
bool PrescribedBodies<D>::carries(int body) const {
  return std::any_of(bodies_.begin(), bodies_.end(),
                     [&](const Body& b) { return b.motion.body == body; });
}

template <int D>
void PrescribedBodies<D>::pose(const Body& b, const Vec<D>& x0, double t, Vec<D>& x,
                               Vec<D>& v) const {
  const PrescribedMotion& m = b.motion;
  Vec<D> d, rate;
  for (int a = 0; a < D; ++a) {
    const auto s = m.position[a].at(t);
    d[a] = s.value - m.position[a].at(0.0).value;
    rate[a] = s.rate;
  }
  const auto theta = m.angle.at(t);
  Vec<D> pivot;
  for (int a = 0; a < D; ++a)
    pivot[a] = m.pivot[a];
  const Vec<D> r = rotation<D>(theta.value - m.angle.at(0.0).value, m.axis) * (x0 - pivot);
  x = pivot + d + r;
  v = rate + spin<D>(theta.rate, m.axis, r);
}

template <int D>
void PrescribedBodies<D>::locate(const Particles<D>& P) {
  if (!empty()) slot_of_id_ = slots_by_id(P);
}

template <int D>
void PrescribedBodies<D>::velocity(double t, std::vector<Vec<D>>& v) const {
  Vec<D> x;
  for (const auto& b : bodies_)
    for (std::size_t p = 0; p < b.ids.size(); ++p)
      if (const std::uint32_t i = slot_of_id_[b.ids[p]]; i != kAbsentSlot)
        pose(b, b.x0[p], t, x, v[i]);
}

template <int D>
void PrescribedBodies<D>::place(Particles<D>& P, double t) const {
  for (const auto& b : bodies_)
    for (std::size_t p = 0; p < b.ids.size(); ++p)
      if (const std::uint32_t i = slot_of_id_[b.ids[p]]; i != kAbsentSlot)
        pose(b, b.x0[p], t, P.x[i], P.v[i]);
}

template <int D>
std::vector<double> PrescribedBodies<D>::sample_times(double end) const {
  std::vector<double> times;
  constexpr int samples = 2000;
  for (int k = 0; k <= samples; ++k)
    times.push_back(end * k / samples);
  for (const auto& b : bodies_) {
    for (const auto& s : b.motion.position)
      if (s.moves() && s.end() < end) times.push_back(s.end());
    if (b.motion.angle.moves() && b.motion.angle.end() < end) times.push_back(b.motion.angle.end());
  }
  std::sort(times.begin(), times.end());
  return times;
}

template <int D>
template <class F>
void PrescribedBodies<D>::for_each_corner(double end, F&& f) const {
  Vec<D> x, v;
  for (const double t : sample_times(end))
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      const Body& b = bodies_[k];
      if (b.ids.empty()) continue;
      for (int corner = 0; corner < (1 << D); ++corner) {
        Vec<D> c0;
        for (int a = 0; a < D; ++a)
          c0[a] = (corner >> a) & 1 ? b.hi[a] : b.lo[a];
        pose(b, c0, t, x, v);
        if (!f(t, static_cast<int>(k), x, v)) return;
      }
    }
}

template <int D>
auto PrescribedBodies<D>::first_exit(const Domain<D>& domain, double end) const
    -> std::optional<Exit> {
  std::optional<Exit> exit;
  for_each_corner(end, [&](double t, int body, const Vec<D>& x, const Vec<D>&) {
    if (!domain.contains(x)) exit = Exit{t, body, x};
    return !exit;
  });
  return exit;
}

template <int D>
double PrescribedBodies<D>::fastest(double end) const {
  double most = 0.0;
  for_each_corner(end, [&](double, int, const Vec<D>&, const Vec<D>& v) {
    most = std::max(most, v.norm());
    return true;
  });
  return most;
}

template class PrescribedBodies<2>;
template class PrescribedBodies<3>;

} // namespace isph
