// The Louvain erosional dam break (assets/scenes/louvain_2d.yaml; Fraccarollo & Capart 2002, the
// setup in docs/method.md). No measured profiles are public (the seed paper compares with
// photographs), so the tests check what must hold of any run: it goes without blow-up, the soil's
// particles and mass are conserved exactly, the dry bed far downstream stays put, and the water
// erodes the bed behind the gate. The full runs (both variants, to 1 s, at the scene's resolution)
// are labelled validation and write their fronts and erosion to validation-results/.
#include "isph/io/profiles.hpp"
#include "scene_support.hpp"
#include <fmt/format.h>
#include <gtest/gtest.h>

namespace {

struct LouvainRun {
  std::vector<double> times, front, eroded;
  std::size_t soil0 = 0, soil1 = 0;
  double mass0 = 0, mass1 = 0, max_depth = 0, downstream_soil_speed = 0;
};

template <class T>
double soil_mass(const isph::Particles<2>& P, T& count) {
  double m = 0;
  count = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == isph::Phase::Soil) m += P.m[i], ++count;
  return m;
}

LouvainRun run_louvain(const std::vector<std::string>& overrides, double end) {
  auto sc = scene::load_scene(ISPH_SCENES_DIR "/louvain_2d.yaml", overrides);
  auto p = scene::seed_particles<2>(sc);
  isph::Simulation<2> sim(sc.config, std::move(p));
  const double dx = sc.config.dx, interval = sc.config.time.output_interval;
  const auto& P = sim.particles();
  const auto profile = [&] { return isph::height_profile(P, 0.0, 2.0, dx, dx); };
  const auto initial = profile();
  LouvainRun r;
  r.mass0 = soil_mass(P, r.soil0);
  for (int k = 1; k * interval <= end * (1 + 1e-9); ++k) {
    testing_support::run_until(sim, k * interval);
    const auto now = profile();
    const auto change = isph::bed_change(initial, now);
    r.times.push_back(sim.time());
    r.front.push_back(isph::front_position(now, dx));
    r.eroded.push_back(change.eroded);
    r.max_depth = std::max(r.max_depth, change.max_depth);
  }
  r.mass1 = soil_mass(P, r.soil1);
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == isph::Phase::Soil && P.x[i][0] > 1.8)
      r.downstream_soil_speed = std::max(r.downstream_soil_speed, P.v[i].norm());
  return r;
}

void check_conservation(const LouvainRun& r) {
  EXPECT_EQ(r.soil1, r.soil0);
  EXPECT_EQ(r.mass1, r.mass0); // the same particles of the same masses: bit for bit
}

// dx = 0.01 (a quarter of the scene's particles) to 0.3 s: the wave has left the gate. Measured:
// front 1.17 m, eroded 3.0e-4 m^2, deepest 1.01 cm, dry bed at x > 1.8 m at most 5.1e-4 m/s (its
// top row is at p = 0, so a cohesionless Bingham soil has no yield stress there; 8.9e-3 m/s with
// the harmonic viscosity mean inside the soil, before this session's last change).
TEST(Louvain, CoarseShortRunConservesSoilAndErodes) {
  const auto r = run_louvain({"dx=0.01"}, 0.3);
  check_conservation(r);
  fmt::print("Louvain dx = 0.01, t = 0.3 s: front {:.3f} m, eroded {:.2e} m^2, deepest {:.4f} m, "
             "downstream soil speed {:.2e} m/s\n",
             r.front.back(), r.eroded.back(), r.max_depth, r.downstream_soil_speed);
  EXPECT_GT(r.front.back(), 1.1);           // the wave has run out over the bed
  EXPECT_GT(r.eroded.back(), 0.0);          // and eroded it behind the gate
  EXPECT_LT(r.max_depth, 0.06);             // not through to the floor
  EXPECT_LT(r.downstream_soil_speed, 1e-2); // the dry bed ahead of the wave stays put
}

void full_run(bool suspension) {
  const auto r = run_louvain({fmt::format("suspension.enabled={}", suspension)}, 1.0);
  check_conservation(r);
  auto csv = testing_support::result_csv(
      fmt::format("louvain_2d_{}.csv", suspension ? "suspension" : "no_suspension"),
      fmt::format("Louvain 2D, dx = 0.005, suspension {}", suspension ? "on" : "off"));
  csv << "time,front_x,eroded_area\n";
  for (std::size_t k = 0; k < r.times.size(); ++k)
    csv << r.times[k] << "," << r.front[k] << "," << r.eroded[k] << "\n";
  fmt::print("Louvain 2D, suspension {}: front at 0.25/0.5/0.75/1 s {:.3f} {:.3f} {:.3f} {:.3f} m, "
             "deepest erosion {:.4f} m\n",
             suspension ? "on" : "off", r.front[4], r.front[9], r.front[14], r.front[19],
             r.max_depth);
  EXPECT_LT(r.downstream_soil_speed, 1e-2);
}

TEST(LouvainValidation, WithSuspension2D) {
  full_run(true);
}
TEST(LouvainValidation, WithoutSuspension2D) {
  full_run(false);
}

} // namespace
