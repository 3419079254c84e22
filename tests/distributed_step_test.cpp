// The whole step over 1, 2 and 3 ranks against the same scene on one rank: a hydrostatic tank and
// a dry dam break built from particles, run on every rank over MPI_COMM_WORLD and, for reference,
// alone on rank 0. Checked: the particle count and mass over the ranks exact and every id owned
// exactly once at every step (no particle lost or doubled by a migration), and positions,
// velocities and pressures equal to the one-rank run's within what the PPE's tolerance leaves
// (the two solve to 1e-10 with differently ordered sums: docs/parallel.md).
#include "isph/scheme/simulation.hpp"
#include "isph/scheme/time_loop.hpp"
#include <algorithm>
#include <cstdio>
#include <gtest/gtest.h>
#include <map>

namespace {

int world_rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

/// Water `water_w` x `water_h` at the left of a box `box_w` wide with three wall layers.
isph::Particles<2> box_of_water(double dx, double water_w, double water_h, double box_w) {
  isph::Particles<2> P;
  const double rho = 1000.0, mass = rho * dx * dx;
  const int layers = 3, nx = static_cast<int>(box_w / dx + 0.5),
            ny = static_cast<int>(2 * water_h / dx + 0.5);
  for (int i = -layers; i < nx + layers; ++i)
    for (int j = -layers; j < ny; ++j) {
      const isph::Vec<2> x((i + 0.5) * dx, (j + 0.5) * dx);
      const bool inside = i >= 0 && i < nx && j >= 0;
      const bool water = inside && x[0] < water_w && x[1] < water_h;
      if (inside && !water) continue;
      P.add(x, isph::Vec<2>::Zero(), mass, rho, water ? isph::Phase::Water : isph::Phase::Wall,
            water ? 0 : 1);
    }
  return P;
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

void compare_with_one_rank(const char* name, double water_w, double water_h, double box_w,
                           double end, double x_tol, double v_tol, double p_tol) {
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const int rank = world_rank();
  const double dx = 0.02;
  isph::SimulationConfig cfg;
  cfg.dx = dx;
  cfg.time.end = end;
  cfg.pressure.tolerance = 1e-10;
  cfg.domain_lo = {-6 * dx, -6 * dx, 0.0};
  cfg.domain_hi = {box_w + 6 * dx, 3 * water_h, 0.0};
  isph::validate(cfg);
  const isph::Particles<2> everything = box_of_water(dx, water_w, water_h, box_w);
  const std::size_t count = everything.size();
  double water_mass = 0.0;
  for (std::size_t i = 0; i < count; ++i)
    if (everything.phase[i] == isph::Phase::Water) water_mass += everything.m[i];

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
    EXPECT_NEAR(s.total_mass, water_mass, 1e-12 * water_mass) << name << " step " << s.step;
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

TEST(DistributedStep, HydrostaticTankAsOnOneRank) {
  compare_with_one_rank("hydrostatic tank", 0.5, 0.5, 0.5, 0.2, 1e-9, 1e-7, 1e-4);
}

TEST(DistributedStep, DamBreakAsOnOneRank) {
  compare_with_one_rank("dry dam break", 0.3, 0.6, 1.2, 0.1, 1e-9, 1e-7, 1e-4);
}

} // namespace
