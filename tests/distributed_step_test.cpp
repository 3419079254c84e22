// The whole step over 1, 2 and 3 ranks against the same scene on one rank: eight cases built from
// particles (a hydrostatic tank, dam breaks dry and over Bingham or elastic soil, free boxes; see
// docs/parallel.md), run on every rank over MPI_COMM_WORLD and, for reference, alone on rank 0.
// Checked: the particle count and mass over the ranks exact and every id owned exactly once at
// every step (no particle lost or doubled by a migration), and positions, velocities and pressures
// equal to the one-rank run's within what the PPE's tolerance leaves (the two solve to a density
// change of 1e-14 a step, with differently ordered sums) and the neighbour lists' single-precision
// kernel values amplify (a position that differs by 1e-13 m rounds a pair's W to the other float
// now and then, 6e-8 of it: up to 1.5e-4 Pa in the dam break; a missing ghost or pair costs
// pascals).
#include "isph/scheme/simulation.hpp"
#include "isph/scheme/time_loop.hpp"
#include <algorithm>
#include <cstdio>
#include <functional>
#include <gtest/gtest.h>
#include <map>

namespace {

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

/// What fills a box: the phase at a lattice point inside it, or Wall for none.
using Fill = std::function<isph::Phase(const isph::Vec<2>&)>;

/// A box `box_w` wide and `2 height` high with three wall layers (walls of 1000 kg/m^3), filled
/// by `fill` on the lattice of spacing dx (water 1000 kg/m^3, soil `soil_rho`).
isph::Particles<2> box(double dx, double box_w, double height, const Fill& fill, double soil_rho) {
  isph::Particles<2> P;
  const int layers = 3, nx = static_cast<int>(box_w / dx + 0.5),
            ny = static_cast<int>(2 * height / dx + 0.5);
  for (int i = -layers; i < nx + layers; ++i)
    for (int j = -layers; j < ny; ++j) {
      const isph::Vec<2> x((i + 0.5) * dx, (j + 0.5) * dx);
      const bool inside = i >= 0 && i < nx && j >= 0;
      const isph::Phase ph = inside ? fill(x) : isph::Phase::Wall;
      // Off the lattice by up to 1e-6 dx (the same on every rank), so that no pair lies at exactly
      // the kernel's support, where whether it is a neighbour is a matter of rounding.
      const double k = std::sin(12.9898 * i + 78.233 * j) * 43758.5453;
      const isph::Vec<2> off(k - std::floor(k) - 0.5, std::cos(k) * 0.5);
      if (inside && ph == isph::Phase::Wall) continue;
      const bool soil = ph == isph::Phase::Soil || ph == isph::Phase::ElasticSoil;
      const double rho = soil ? soil_rho : 1000.0;
      // Bodies: 0 the fluid, 1 the walls, 2 a structure.
      const int body = ph == isph::Phase::Wall ? 1 : ph == isph::Phase::Structure ? 2 : 0;
      P.add(x + 1e-6 * dx * off, isph::Vec<2>::Zero(), rho * dx * dx, rho, ph,
            static_cast<std::uint16_t>(body));
    }
  return P;
}

/// A column `w` x `h` of `fluid` at the left of the box.
Fill column(double w, double h, isph::Phase fluid) {
  return [=](const isph::Vec<2>& x) { return x[0] < w && x[1] < h ? fluid : isph::Phase::Wall; };
}

struct State {
  std::map<std::uint32_t, std::array<double, 5>> by_id; ///< x, y, vx, vy, p
};

/// Every rank's owned particles, gathered on rank 0 by id.
State gather_owned(const isph::Simulation<2>& sim) {
  const auto& P = sim.particles();
  const int n = static_cast<int>(sim.owned());
  std::vector<double> mine;
  std::vector<std::uint32_t> ids(P.id.begin(), P.id.begin() + n);
  for (int i = 0; i < n; ++i)
    mine.insert(mine.end(), {P.x[i][0], P.x[i][1], P.v[i][0], P.v[i][1], P.p[i]});
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  std::vector<int> counts(ranks), at(ranks, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  for (int r = 1; r < ranks; ++r)
    at[r] = at[r - 1] + counts[r - 1];
  const int total = at.back() + counts.back();
  std::vector<std::uint32_t> all_ids(world_rank() == 0 ? total : 0);
  MPI_Gatherv(ids.data(), n, MPI_UINT32_T, all_ids.data(), counts.data(), at.data(), MPI_UINT32_T,
              0, MPI_COMM_WORLD);
  std::vector<int> counts5(counts), at5(at);
  for (int r = 0; r < ranks; ++r)
    counts5[r] *= 5, at5[r] *= 5;
  std::vector<double> values(world_rank() == 0 ? 5 * total : 0);
  MPI_Gatherv(mine.data(), 5 * n, MPI_DOUBLE, values.data(), counts5.data(), at5.data(), MPI_DOUBLE,
              0, MPI_COMM_WORLD);
  State s;
  for (int k = 0; k < static_cast<int>(all_ids.size()); ++k) {
    std::array<double, 5> v;
    std::copy(values.begin() + 5 * k, values.begin() + 5 * k + 5, v.begin());
    EXPECT_TRUE(s.by_id.emplace(all_ids[k], v).second) << "id " << all_ids[k] << " owned twice";
  }
  return s;
}

void compare_with_one_rank(const char* name, const Fill& fill, double height, double box_w,
                           double end, double x_tol, double v_tol, double p_tol,
                           double structure_density = 0.0) {
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const int rank = world_rank();
  const double dx = 0.02;
  isph::SimulationConfig cfg;
  cfg.dx = dx;
  cfg.time.end = end;
  cfg.pressure.density_error = 1e-14;
  cfg.domain_lo = {-6 * dx, -6 * dx, 0.0};
  cfg.domain_hi = {box_w + 6 * dx, 3 * height, 0.0};
  if (structure_density > 0.0) cfg.free_bodies = {2}, cfg.structure.density = structure_density;
  isph::validate(cfg);
  const isph::Particles<2> everything = box(dx, box_w, height, fill, cfg.soil.density);
  const std::size_t count = everything.size();
  double fluid_mass = 0.0;
  for (std::size_t i = 0; i < count; ++i)
    if (isph::is_fluid(everything.phase[i])) fluid_mass += everything.m[i];

  isph::Simulation<2> spread(cfg, isph::share_of_seeded(everything, MPI_COMM_WORLD),
                             MPI_COMM_WORLD);
  if (ranks > 1) {
    ASSERT_NE(spread.ranks(), nullptr);
    EXPECT_GT(spread.ranks()->halo().ghosts, 0);
  }
  long steps = 0;
  isph::run_until<2>(spread, end, [&](const isph::StepStats& s) {
    ++steps;
    EXPECT_EQ(s.particles, count) << name << " step " << s.step;
    EXPECT_NEAR(s.total_mass, fluid_mass, 1e-12 * fluid_mass) << name << " step " << s.step;
    const State st = gather_owned(spread);
    if (rank == 0) {
      EXPECT_EQ(st.by_id.size(), count) << name << " step " << s.step;
    }
    return isph::Continue::Yes;
  });
  const State got = gather_owned(spread);
  if (rank != 0) return;
  isph::Simulation<2> alone(cfg, everything);
  isph::run_until<2>(alone, end, {});
  EXPECT_EQ(alone.steps(), steps) << name;
  double dx_max = 0, dv_max = 0, dp_max = 0;
  const auto& P = alone.particles();
  for (std::size_t i = 0; i < P.size(); ++i) {
    const auto it = got.by_id.find(P.id[i]);
    ASSERT_NE(it, got.by_id.end()) << name << ": id " << P.id[i] << " missing";
    const auto& g = it->second;
    dx_max = std::max({dx_max, std::abs(g[0] - P.x[i][0]), std::abs(g[1] - P.x[i][1])});

    dv_max = std::max({dv_max, std::abs(g[2] - P.v[i][0]), std::abs(g[3] - P.v[i][1])});
    dp_max = std::max(dp_max, std::abs(g[4] - P.p[i]));
  }
  std::printf("%s on %d rank(s), %ld steps to t = %g s: largest |dx| %.3g m, |dv| %.3g m/s, "
              "|dp| %.3g Pa against one rank\n",
              name, ranks, steps, end, dx_max, dv_max, dp_max);
  EXPECT_LE(dx_max, x_tol) << name;
  EXPECT_LE(dv_max, v_tol) << name;
  EXPECT_LE(dp_max, p_tol) << name;
}

using isph::Phase;

TEST(DistributedStep, HydrostaticTankAsOnOneRank) {
  // The pressure to 1e-3 Pa, as the other cases: the rounding the ranks' sums leave is amplified
  // by the run's sequence of steps, 7.9e-6 Pa on 3 ranks with steps cut short only to land on the
  // end, 2.5e-4 with the same 89 steps made equal (|dx| 4e-12 m either way; docs/parallel.md).
  compare_with_one_rank("hydrostatic tank", column(0.5, 0.5, Phase::Water), 0.5, 0.5, 0.2, 1e-9,
                        1e-7, 1e-3);
}

TEST(DistributedStep, DamBreakAsOnOneRank) {
  compare_with_one_rank("dry dam break", column(0.3, 0.6, Phase::Water), 0.6, 1.2, 0.1, 1e-9, 1e-7,
                        1e-3);
}

TEST(DistributedStep, BinghamSoilColumnAsOnOneRank) {
  // The soil's viscous predictor is implicit (a CG solve a component over the ranks, to 1e-8).
  compare_with_one_rank("Bingham soil column", column(0.2, 0.3, Phase::Soil), 0.3, 0.6, 0.05, 1e-9,
                        1e-6, 1e-3);
}

TEST(DistributedStep, DamBreakOverASoilBedAsOnOneRank) {
  // Louvain's case in small: water over a soil bed, the interface (half-space fractions, the
  // segment densities) and the suspension layers across the ranks' cuts.
  const Fill water_on_soil = [](const isph::Vec<2>& x) {
    return x[1] < 0.1 ? Phase::Soil : x[0] < 0.3 && x[1] < 0.5 ? Phase::Water : Phase::Wall;
  };
  compare_with_one_rank("dam break over soil", water_on_soil, 0.5, 1.0, 0.05, 1e-9, 1e-6, 1e-3);
}

TEST(DistributedStep, BoxDroppedIntoWaterAsOnOneRank) {
  // A free box (500 kg/m^3) across the ranks' cut, dropped onto a pool: its load and drag summed
  // over the ranks, the coupling's quasi-Newton least squares over every rank's iterates.
  const Fill pool_and_box = [](const isph::Vec<2>& x) {
    if (x[1] < 0.3) return Phase::Water;
    return x[0] > 0.3 && x[0] < 0.7 && x[1] > 0.34 && x[1] < 0.44 ? Phase::Structure : Phase::Wall;
  };
  compare_with_one_rank("box dropped into water", pool_and_box, 0.4, 1.0, 0.15, 1e-9, 1e-6, 1e-3,
                        500.0);
}

TEST(DistributedStep, BoxOnTheFloorAsOnOneRank) {
  // A concrete box (2800 kg/m^3) standing on the floor of a pool across the ranks' cut: its
  // contact with the floor (the springs' share of the body's mass over every rank's contacts).
  const Fill pool_and_box = [](const isph::Vec<2>& x) {
    if (x[0] > 0.3 && x[0] < 0.7 && x[1] < 0.1) return Phase::Structure;
    return x[1] < 0.2 ? Phase::Water : Phase::Wall;
  };
  compare_with_one_rank("box on the floor", pool_and_box, 0.3, 1.0, 0.1, 1e-9, 1e-6, 1e-3, 2800.0);
}

TEST(DistributedStep, BoxOnASoilBedAsOnOneRank) {
  // A concrete box standing on a soil bed under water, across the ranks' cut: the soil's suction
  // beside a free body, the implicit viscous drag on it, the gap rules.
  const Fill bed_and_box = [](const isph::Vec<2>& x) {
    if (x[1] < 0.1) return Phase::Soil;
    if (x[0] > 0.3 && x[0] < 0.7 && x[1] < 0.2) return Phase::Structure;
    return x[1] < 0.25 ? Phase::Water : Phase::Wall;
  };
  compare_with_one_rank("box on a soil bed", bed_and_box, 0.3, 1.0, 0.1, 1e-9, 1e-6, 1e-3, 2800.0);
}

TEST(DistributedStep, WaterSealedUnderAStructureAsOnOneRank) {
  // A fixed inverted U (seven layers thick, thicker than the kernel's support) standing on the
  // floor across the ranks' cut seals the water under it from the free surface outside: an island
  // of the PPE over both ranks, pinned at the same particle (its highest fluid, of those as high
  // the smallest id) as on one.
  const Fill sealed = [](const isph::Vec<2>& x) {
    const bool lid = x[0] > 0.1 && x[0] < 0.9 && x[1] < 0.26;
    const bool under = x[0] > 0.24 && x[0] < 0.76 && x[1] < 0.12;
    if (lid && !under) return Phase::Structure;
    return x[1] < 0.3 ? Phase::Water : Phase::Wall;
  };
  compare_with_one_rank("water sealed under a structure", sealed, 0.35, 1.0, 0.05, 1e-9, 1e-7,
                        1e-3);
}

TEST(DistributedStep, DamBreakOverAnElasticBedAsOnOneRank) {
  // The elastic soil, held whole by every rank (the loads on it from the ranks that own its
  // particles): its geostatic start under the water at rest, its coupling with the water.
  const Fill water_on_elastic_soil = [](const isph::Vec<2>& x) {
    return x[1] < 0.1 ? Phase::ElasticSoil : x[0] < 0.3 && x[1] < 0.4 ? Phase::Water : Phase::Wall;
  };
  compare_with_one_rank("dam break over an elastic bed", water_on_elastic_soil, 0.4, 1.0, 0.05,
                        1e-9, 1e-6, 1e-3);
}

} // namespace
