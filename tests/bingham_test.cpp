// Bingham plane Poiseuille flow (Eq. 19-21 with phi = 0, so that the yield stress is the
// cohesion): walls at y = 0 and y = 2h, driving G = rho g_x, plastic viscosity mu_p, yield stress
// tau_y = Bn G h. The closed form (tests/reference/bingham_plane_poiseuille_analytic_profiles.csv),
// from tau = G |y - h| and tau = tau_y + mu_p |du/dy| where tau > tau_y, with e = |y - h| and
// y0 = tau_y / G: u = G / (2 mu_p) ((h^2 - e^2) - 2 y0 (h - e)) for e >= y0, and the plug
// u = G (h - y0)^2 / (2 mu_p) for e < y0. The steady profile must be within 3 % of its maximum (the
// plug velocity) everywhere, and the plug 2 y0 = 2 tau_y / G wide within 2 dx. The plug edge is
// where the sheared profile stops shearing: the vertex of the parabola u = a + b |y| + c y^2 fitted
// to the particles of the sheared layers (u between 20 % and 90 % of the plug velocity), exact for
// the closed form. Also reported: the width of the particles moving within 0.1 % of the plug
// velocity.
// Run at h = 60 dx: the kernel smooths the kink of the profile at the plug edge, so the shear rate
// is underestimated and the apparent viscosity overestimated within a support of the plug, an
// error of first order in dx (Bn = 0.5: 7 % at h = 20 dx, 2.8 % at 40 dx, 1.6 % at 60 dx). For the
// same reason hardly a particle reaches the viscosity cap (a smoothed shear rate below
// tau_y / mu_max); their extent is reported too.
#include "isph/soil/bingham.hpp"
#include "support.hpp"
#include <Eigen/Dense>
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace {

/// The closed form (y measured from the channel centre): u* = u mu_p / (G h^2).
double bingham_u_star(double Bn, double eta) {
  const double e = std::abs(eta);
  if (e <= Bn) return 0.5 * (1 - Bn) * (1 - Bn);
  return 0.5 * (1 - e * e) - Bn * (1 - e);
}

TEST(Bingham, ClosedFormMatchesReferenceTable) {
  const auto rows =
      testing_support::read_reference("bingham_plane_poiseuille_analytic_profiles.csv");
  ASSERT_GT(rows.size(), 50u);
  for (const auto& r : rows)
    EXPECT_NEAR(bingham_u_star(r[0], r[1]), r[2], 1e-9) << "Bn " << r[0] << " eta " << r[1];
}

TEST(Bingham, ViscosityLaw) {
  isph::Soil s;
  s.viscosity = 0.1;
  s.viscosity_max = 100.0;
  s.cohesion = 2.0;
  s.friction_angle = 45.0;
  // tau_y = c + p tan(phi) = 2 + 3 = 5 Pa; mu = 0.1 + 5 / 1 at |S| = 1.
  EXPECT_NEAR(isph::yield_stress(s, 3.0), 5.0, 1e-12);
  EXPECT_NEAR(isph::yield_stress(s, -3.0), 2.0, 1e-12); // suction: cohesion only
  EXPECT_NEAR(isph::bingham_viscosity(s, 3.0, 1.0), 5.1, 1e-12);
  EXPECT_EQ(isph::bingham_viscosity(s, 3.0, 0.0), 100.0);  // unyielded: the cap
  EXPECT_EQ(isph::bingham_viscosity(s, 3.0, 0.01), 100.0); // 0.1 + 500 capped
  s.model = isph::SoilModel::Newtonian;
  EXPECT_EQ(isph::bingham_viscosity(s, 3.0, 0.01), 0.1);
}

struct BinghamResult {
  double worst = 0.0;        ///< max |u - u_exact| / u_plug over the soil particles
  double plug_width = 0.0;   ///< 2 |y| of the vertex of the sheared layers' parabola [m]
  double flat_width = 0.0;   ///< extent of the particles within 0.1 % of u_plug, plus dx [m]
  double capped_width = 0.0; ///< extent of the particles at the viscosity cap, plus dx [m]
  double exact_width = 0.0;  ///< 2 y0 [m]
  double dx = 0.0;
};

BinghamResult bingham_poiseuille(double Bn, int per_half_width = 60) {
  // mu_p = 10 Pa s, rho = 1000: viscous time rho h^2 / mu_p = 0.25 s, steady by 1.5 s.
  const double h = 0.05, dx = h / per_half_width, rho = 1000, mu_p = 10, G = 400, L = 8 * dx;
  const double tau_y = Bn * G * h, u_plug = bingham_u_star(Bn, 0.0) * G * h * h / mu_p;
  isph::LatticeCase<2> lattice(dx);
  auto& c = lattice.config();
  c.gravity = {G / rho, 0, 0};
  c.periodic = {true, false, false};
  c.soil.model = isph::SoilModel::Bingham;
  c.soil.density = rho;
  c.soil.viscosity = mu_p;
  c.soil.viscosity_max = 1e4 * mu_p;
  c.soil.cohesion = tau_y;
  c.soil.friction_angle = 0;
  lattice.domain({0, -4 * dx}, {L, 2 * h + 4 * dx});
  lattice.box(isph::Region::Wall, {{0, -4 * dx}, {L, 0}});
  lattice.box(isph::Region::Wall, {{0, 2 * h}, {L, 2 * h + 4 * dx}});
  lattice.box(isph::Region::Soil, {{0, 0}, {L, 2 * h}});
  auto sim = testing_support::simulation_of(lattice);
  testing_support::run_until(*sim, 1.5);
  const auto& P = sim->particles();
  BinghamResult r;
  r.dx = dx;
  r.exact_width = 2 * tau_y / G;
  auto csv = testing_support::result_csv(
      fmt::format("bingham_poiseuille_Bn{}.csv", Bn),
      fmt::format("Bingham plane Poiseuille, Bn = {}, h = {} dx, t = 1.5 s", Bn, per_half_width));
  csv << "y,u_sim,u_exact,mu\n";
  double u_top = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == isph::Phase::Soil) u_top = std::max(u_top, P.v[i][0]);
  struct Extent {
    double lo = 1e9, hi = -1e9;
    void add(double y) { lo = std::min(lo, y), hi = std::max(hi, y); }
    double width(double dx) const { return hi >= lo ? hi - lo + dx : 0.0; }
  } flat, capped;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero(); // least squares of the sheared layers' parabola
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.phase[i] != isph::Phase::Soil) continue;
    const double y = P.x[i][1] - h;
    const double exact = bingham_u_star(Bn, y / h) * G * h * h / mu_p;
    r.worst = std::max(r.worst, std::abs(P.v[i][0] - exact) / u_plug);
    r.worst = std::max(r.worst, std::abs(P.v[i][1]) / u_plug);
    if (P.v[i][0] >= (1 - 1e-3) * u_top) flat.add(y);
    if (P.v[i][0] > 0.2 * u_top && P.v[i][0] < 0.9 * u_top) {
      const Eigen::Vector3d basis(1.0, std::abs(y), y * y);
      normal += basis * basis.transpose();
      moment += basis * P.v[i][0];
    }
    if (P.mu[i] >= 0.999 * 1e4 * mu_p) capped.add(y);
    csv << P.x[i][1] << "," << P.v[i][0] << "," << exact << "," << P.mu[i] << "\n";
  }
  const Eigen::Vector3d abc = normal.ldlt().solve(moment);
  r.plug_width = std::max(0.0, -abc[1] / abc[2]); // 2 |y| at du/d|y| = b + 2 c |y| = 0
  r.flat_width = flat.width(dx);
  r.capped_width = capped.width(dx);
  fmt::print("Bingham Poiseuille Bn = {}, h = {} dx: worst error {:.2f} % of the plug velocity, "
             "plug {:.4f} m (exact {:.4f} m, {:+.1f} dx); within 0.1 % of the plug velocity {:.4f} "
             "m, at the viscosity cap {:.4f} m\n",
             Bn, per_half_width, 100 * r.worst, r.plug_width, r.exact_width,
             (r.plug_width - r.exact_width) / dx, r.flat_width, r.capped_width);
  return r;
}

TEST(Bingham, PlanePoiseuilleBn02) {
  const auto r = bingham_poiseuille(0.2);
  EXPECT_LT(r.worst, 0.03);
  EXPECT_NEAR(r.plug_width, r.exact_width, 2 * r.dx);
}

TEST(Bingham, PlanePoiseuilleBn05) {
  const auto r = bingham_poiseuille(0.5);
  EXPECT_LT(r.worst, 0.03);
  EXPECT_NEAR(r.plug_width, r.exact_width, 2 * r.dx);
}

} // namespace
