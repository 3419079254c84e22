#include "isph/bodies/rigid.hpp"
#include "isph/core/ranks.hpp"
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace isph {

namespace {

/// The rotation by the vector a (its length the angle): Rodrigues' formula; in 2D a(0) is the
/// angle.
template <int D>
Mat<D> rotation_by(const Vec<D>& a) {
  Mat<D> R = Mat<D>::Identity();
  if constexpr (D == 2) {
    const double c = std::cos(a[0]), s = std::sin(a[0]);
    R << c, -s, s, c;
  } else {
    const double angle = a.norm();
    if (angle == 0.0) return R;
    const Vec<D> k = a / angle;
    Mat<D> K;
    K << 0, -k[2], k[1], k[2], 0, -k[0], -k[1], k[0], 0;
    R += std::sin(angle) * K + (1.0 - std::cos(angle)) * K * K;
  }
  return R;
}

/// r x f: in 2D the z component, in component 0.
template <int D>
Vec<D> moment(const Vec<D>& r, const Vec<D>& f) {
  Vec<D> m = Vec<D>::Zero();
  if constexpr (D == 2)
    m[0] = r[0] * f[1] - r[1] * f[0];
  else
    m = r.cross(f);
  return m;
}

} // namespace

template <int D>
RigidBodies<D>::RigidBodies(const Particles<D>& P, const std::vector<int>& free, double density,
                            double dx) {
  const double m = density * std::pow(dx, D);
  for (const int b : free) {
    Body body;
    std::vector<Vec<D>> x;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.phase[i] == Phase::Structure && P.body[i] == b) {
        body.ids.push_back(P.id[i]);
        x.push_back(P.x[i]);
        body.V += P.v[i]; // the scene's initial velocity (no initial spin)
      }
    if (x.empty()) continue;
    const double n = static_cast<double>(x.size());
    body.mass = m * n;
    body.V /= n;
    for (const auto& xi : x)
      body.c += xi / n;
    // Point masses plus each particle's own cell (a square or cube of side dx: m dx^2 / 6).
    for (const auto& xi : x) {
      const Vec<D> r = xi - body.c;
      body.r0.push_back(r);
      if constexpr (D == 2)
        body.inertia(0, 0) += m * (r.squaredNorm() + dx * dx / 6.0);
      else
        body.inertia +=
            m * ((r.squaredNorm() + dx * dx / 6.0) * Mat<D>::Identity() - r * r.transpose());
    }
    bodies_.push_back(std::move(body));
  }
}

template <int D>
void RigidBodies<D>::advance(Body& b, const Vec<D>& gravity, double dt) const {
  // Semi-implicit Euler: velocities from the load (the viscous drag implicit in them), then the
  // pose from the new velocities.
  b.V += dt * (b.force + b.mass * gravity) / (b.mass + dt * b.drag);
  b.c += dt * b.V;
  if constexpr (D == 2) {
    b.omega[0] += dt * b.torque[0] / (b.inertia(0, 0) + dt * b.spin_drag);
  } else {
    const Mat<D> I = b.R * b.inertia * b.R.transpose();
    b.omega += dt * (I + dt * b.spin_drag * Mat<D>::Identity()).inverse() *
               (b.torque - b.omega.cross(I * b.omega));
  }
  b.R = rotation_by<D>(dt * b.omega) * b.R;
}

template <int D>
Vec<D> RigidBodies<D>::particle_velocity(const Body& b, const Vec<D>& r) const {
  if constexpr (D == 2)
    return b.V + b.omega[0] * Vec<D>(-r[1], r[0]);
  else
    return b.V + b.omega.cross(r);
}

template <int D>
void RigidBodies<D>::locate(const Particles<D>& P) {
  if (empty()) return;
  owned_ = ranks_ ? ranks_->owned() : P.size();
  std::uint32_t top = 0;
  for (const auto& b : bodies_)
    for (const auto id : b.ids)
      top = std::max(top, id);
  slot_of_id_ = slots_by_id(P, top);
  body_of_slot_.assign(P.size(), -1);
  for (std::size_t k = 0; k < bodies_.size(); ++k)
    for (const auto id : bodies_[k].ids)
      if (slot_of_id_[id] != kAbsentSlot) body_of_slot_[slot_of_id_[id]] = static_cast<int>(k);
}

template <int D>
void RigidBodies<D>::sum_over_ranks(std::vector<double>& values) const {
  if (ranks_) ranks_->sum_in_place(values);
}

template <int D>
void RigidBodies<D>::set_drag(const std::vector<double>& drag) {
  std::vector<double> sums(2 * bodies_.size(), 0.0);
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const Body& b = bodies_[k];
    for (std::size_t p = 0; p < b.ids.size(); ++p) {
      const std::uint32_t i = slot_of_id_[b.ids[p]];
      if (i == kAbsentSlot || i >= owned_) continue; // another rank's
      sums[2 * k] += drag[i];
      sums[2 * k + 1] += drag[i] * (b.R * b.r0[p]).squaredNorm();
    }
  }
  sum_over_ranks(sums);
  for (std::size_t k = 0; k < bodies_.size(); ++k)
    bodies_[k].drag = sums[2 * k], bodies_[k].spin_drag = sums[2 * k + 1];
}

template <int D>
void RigidBodies<D>::save(StateWriter& w) const {
  w.section("rigid bodies");
  w.value<std::uint64_t>(bodies_.size());
  for (const Body& b : bodies_)
    for_each_motion(b, [&](const auto& m) { w.value(m); });
}

template <int D>
void RigidBodies<D>::restore(StateReader& r) {
  r.expect("rigid bodies");
  if (r.value<std::uint64_t>() != bodies_.size())
    throw StateError(r.fmt("the number of free bodies differs from the scene's"));
  for (Body& b : bodies_)
    for_each_motion(b, [&](auto& m) { r.value(m); });
}

template <int D>
int RigidBodies<D>::predict(const Particles<D>&, const Vec<D>& gravity, double dt) {
  start_ = bodies_;
  for (auto& b : bodies_)
    advance(b, gravity, dt);
  return 0;
}

template <int D>
int RigidBodies<D>::respond(const Particles<D>&, const Vec<D>& gravity,
                            const std::vector<Vec<D>>& force, double dt) {
  std::vector<double> load(2 * D * bodies_.size(), 0.0); // each body's force, then its torque
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    Body& b = bodies_[k];
    b = start_[k];
    b.force.setZero();
    b.torque.setZero();
    for (std::size_t p = 0; p < b.ids.size(); ++p) {
      const std::uint32_t i = slot_of_id_[b.ids[p]];
      if (i == kAbsentSlot || i >= owned_) continue; // another rank's
      b.force += force[i];
      b.torque += moment<D>(b.R * b.r0[p], force[i]);
    }
    for (int a = 0; a < D; ++a)
      load[2 * D * k + a] = b.force[a], load[2 * D * k + D + a] = b.torque[a];
  }
  if (ranks_) {
    sum_over_ranks(load);
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      for (int a = 0; a < D; ++a)
        bodies_[k].force[a] = load[2 * D * k + a], bodies_[k].torque[a] = load[2 * D * k + D + a];
    }
  }
  for (auto& b : bodies_)
    advance(b, gravity, dt);
  return 0;
}

template <int D>
void RigidBodies<D>::velocity(std::vector<Vec<D>>& v) const {
  for (const auto& b : bodies_)
    for (std::size_t p = 0; p < b.ids.size(); ++p)
      if (const std::uint32_t i = slot_of_id_[b.ids[p]]; i != kAbsentSlot)
        v[i] = particle_velocity(b, b.R * b.r0[p]);
}

template <int D>
std::vector<std::size_t> RigidBodies<D>::slots(const Particles<D>&) const {
  std::vector<std::size_t> out;
  for (const auto& b : bodies_)
    for (const auto id : b.ids)
      if (const std::uint32_t i = slot_of_id_[id]; i != kAbsentSlot && i < owned_) out.push_back(i);
  return out;
}

template <int D>
void RigidBodies<D>::commit(Particles<D>& P) const {
  for (const auto& b : bodies_)
    for (std::size_t p = 0; p < b.ids.size(); ++p) {
      const std::uint32_t i = slot_of_id_[b.ids[p]];
      if (i == kAbsentSlot) continue;
      const Vec<D> r = b.R * b.r0[p];
      P.x[i] = b.c + r;
      P.v[i] = particle_velocity(b, r);
    }
}

template class RigidBodies<2>;
template class RigidBodies<3>;

} // namespace isph
