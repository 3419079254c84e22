#pragma once
/// \file contact.hpp
/// Contact of the free rigid bodies (rigid.hpp) with walls, fixed structures, the elastic soil and
/// each other, so that a heavy structure comes to rest on the floor or on an elastic bed instead
/// of sinking through it (the water's projection does not hold two boundaries apart). Particles
/// are seeded a spacing dx from their neighbours and their surfaces touch at a distance dx, so a
/// pair closer than dx overlaps by dx - r. Each such pair carries a linear spring and dashpot
/// along the line of centres and Coulomb friction across it (regularised by the same dashpot):
///   f_n = max(0, k (dx - r) - c v_n),  |f_t| = min(mu f_n, c |v_t|),
/// on an effective mass m_e = (m_a^-1 + m_b^-1)^-1 of the pair's shares: a body's mass divided by
/// its number of contact pairs, an elastic-soil particle's own mass, a wall's infinite. The spring
/// gives each body a contact period T of ContactSettings::period_steps steps of `dt` (the largest
/// step the run takes, Simulation::contact_dt()), k = m_e (2 pi / T)^2, and
/// c = 2 zeta m_e (2 pi / T), zeta the damping ratio: the explicit contact is then resolved by the
/// step whatever the body's mass, and the overlap of a body at rest is its load per unit mass
/// times (T / 2 pi)^2, a few per cent of dx.
#include "isph/bodies/rigid.hpp"
#include "isph/core/config.hpp"
#include "isph/core/sph.hpp"
#include <vector>

namespace isph {

/// Adds the contact forces [N, or N/m in 2D] at the current positions and velocities to `force`
/// (store-indexed): on the bodies' particles and, in reaction, on the elastic soil's.
template <int D>
void add_contact_forces(const SphContext<D>& c, const RigidBodies<D>& bodies,
                        const ContactSettings& s, double dx, double dt, std::vector<Vec<D>>& force);

} // namespace isph
