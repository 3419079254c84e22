// The design metrics (apps/isph/metrics.hpp) on a bed changed by hand: a known scour (the top soil
// layer taken off over 0.2 m of the window behind the wall) and a known overtopping (water
// particles moved behind it), against what metrics.csv reports.
#include "isph/bodies/prescribed_bodies.hpp"
#include "metrics.hpp"
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace {
const char* const kScene = R"(
dimension: 2
dx: 0.01
domain: {lo: [-0.05, -0.05], hi: [1.05, 0.5]}
bodies:
  - {name: wall, kind: structure, box: {lo: [0.4, 0.05], hi: [0.5, 0.25]}}
  - {name: flume, kind: container, inner: {lo: [0, 0], hi: [1.0, 0.4]}, open_top: true}
  - {name: bed, kind: soil, box: {lo: [0, 0], hi: [1.0, 0.05]}}
  - {name: water, kind: water, box: {lo: [0, 0.05], hi: [0.3, 0.2]}}
metrics: {structure: wall, behind: [0.5, 1.0]}
time: {end: 0.1, output_interval: 0.1}
)";
constexpr double dx = 0.01;

std::filesystem::path fresh_dir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   (std::string("isph_metrics_test_") +
                    ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return dir;
}

/// The scene above (or `yaml`) at t = 0 with its metrics log in a directory of the test's own.
class Metrics : public ::testing::Test {
protected:
  explicit Metrics(const std::string& yaml = kScene)
      : sc(scene::parse_scene(yaml, "metrics-scene")) {}
  ~Metrics() override { std::filesystem::remove_all(dir); }
  /// The metrics of the particles as the test left them (neighbours rebuilt).
  std::vector<double> measure(double time = 0.1) {
    sim.update_neighbours();
    log.frame(time);
    return app::read_metrics(dir / "metrics.csv").back();
  }
  scene::Scene sc;
  isph::Simulation<2> sim{sc.config, scene::seed_particles<2>(sc)};
  std::filesystem::path dir = fresh_dir();
  app::RunView<2> view{sim};
  app::MetricsLog<2> log{sc, dir, view};
};
} // namespace

TEST_F(Metrics, ScourAndOvertoppingOfAKnownBedChange) {
  auto& P = sim.particles();
  int moved = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    // The top soil layer over x in [0.6, 0.8) goes (to far below the window's columns' reach).
    if (P.phase[i] == isph::Phase::Soil && P.x[i][0] > 0.6 && P.x[i][0] < 0.8 && P.x[i][1] > 0.04) {
      P.phase[i] = isph::Phase::Water;
      P.x[i][0] -= 0.5; // into the reservoir, outside the window
    }
    // Ten water particles land on the bed behind the wall.
    if (P.phase[i] == isph::Phase::Water && moved < 10 && P.x[i][1] > 0.15 && P.x[i][0] < 0.1) {
      P.x[i] = {0.855 + moved * dx, 0.055};
      ++moved;
    }
  }
  ASSERT_EQ(moved, 10);
  const auto row = measure();
  ASSERT_EQ(row.size(), 8u);                // time and the seven metrics
  EXPECT_NEAR(row[1], dx, 1e-12);           // scour depth: one layer
  EXPECT_NEAR(row[2], 0.2 * dx, 1e-12);     // scour area: 0.2 m by one layer
  EXPECT_EQ(row[3], 0.0);                   // a fixed wall does not move
  EXPECT_NEAR(row[7], 10 * dx * dx, 1e-12); // overtopping: ten particles' areas
}

// A water lens opened inside the bed (what a slab lifting off the soil does): the soil above it is
// raised by 3 dx over x in [0.6, 0.8), none leaves its column. The bed's top, read at the lens,
// would drop by the 0.03 m above it; the soil lost is none.
TEST_F(Metrics, ALensInsideTheBedIsNoScour) {
  auto& P = sim.particles();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == isph::Phase::Soil && P.x[i][0] > 0.6 && P.x[i][0] < 0.8 && P.x[i][1] > 0.02)
      P.x[i][1] += 3 * dx;
  const auto h0 = isph::height_profile(P, 0.5, 1.0, dx, dx);
  const auto row = measure();
  EXPECT_EQ(row[1], 0.0); // scour depth
  EXPECT_EQ(row[2], 0.0); // scour area
  // The column's top does drop at the lens (what the metric must not read as scour).
  const auto b = static_cast<std::size_t>((0.7 - 0.5) / dx);
  EXPECT_NEAR(h0.bed[b], 0.02, 1e-12);
}

// The window starting on a lattice column (x = 0.505 m, the bed's columns at 0.005 + k dx): every
// soil particle nudged by 1e-9 m, one column left, the next right. Nothing left any column; with
// bins whose edges lay on the columns, half the bins gained a column and half lost one.
std::string window_on_a_column() {
  std::string yaml = kScene;
  return yaml.replace(yaml.find("behind: [0.5, 1.0]"), 18, "behind: [0.505, 1.0]");
}
class MetricsBins : public Metrics {
protected:
  MetricsBins() : Metrics(window_on_a_column()) {}
};

TEST_F(MetricsBins, ColumnsOnTheWindowsEdgesAreNoScour) {
  auto& P = sim.particles();
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.phase[i] == isph::Phase::Soil)
      P.x[i][0] += static_cast<long>(std::floor(P.x[i][0] / dx)) % 2 ? 1e-9 : -1e-9;
  const auto row = measure();
  EXPECT_EQ(row[1], 0.0); // scour depth
  EXPECT_EQ(row[2], 0.0); // scour area
}

namespace {
// A piston and a flap moved as they are told, no structure: metrics.csv is written all the same,
// with each moving body's centre and rotation.
const char* const kMovingBodies = R"(
dimension: 2
dx: 0.01
domain: {lo: [-0.05, -0.05], hi: [1.05, 0.5]}
bodies:
  - {name: flume, kind: container, inner: {lo: [0, 0], hi: [1.0, 0.4]}, open_top: true}
  - name: piston
    kind: wall
    box: {lo: [0.05, 0], hi: [0.09, 0.25]}
    motion: prescribed
    prescribed:
      x: {sine: {amplitude: 0.02, period: 1.0, ramp: 0}}
  - name: flap
    kind: wall
    box: {lo: [0.8, 0.1], hi: [0.82, 0.3]}
    motion: prescribed
    prescribed:
      angle: {sine: {amplitude: 0.1, period: 2.0, ramp: 0}}
      about: [0.81, 0.1]
  - {name: water, kind: water, box: {lo: [0.09, 0], hi: [0.7, 0.2]}}
time: {end: 1.0, output_interval: 0.5}
)";
} // namespace

class MetricsOfMovingBodies : public Metrics {
protected:
  MetricsOfMovingBodies() : Metrics(kMovingBodies) {}
};

TEST_F(MetricsOfMovingBodies, EachMovingBodysCentreAndRotation) {
  auto& P = sim.particles();
  const isph::Vec<2> piston0 = isph::body_centre(P, 1), flap0 = isph::body_centre(P, 2);
  EXPECT_NEAR(piston0[0], 0.07, 1e-12);
  EXPECT_NEAR(flap0[1], 0.2, 1e-12);
  // Where the motions have them a quarter of the piston's period on.
  const double t = 0.25;
  isph::PrescribedBodies<2> moving(P, sc.config.prescribed);
  moving.locate(P);
  moving.place(P, t);
  const auto row = measure(t);
  ASSERT_EQ(row.size(), 7u); // time, then x, y and rotation of each
  EXPECT_NEAR(row[1], piston0[0] + 0.02, 5e-6);
  EXPECT_NEAR(row[2], piston0[1], 5e-6);
  EXPECT_EQ(row[3], 0.0);
  const double angle = 0.1 * std::sin(M_PI * t); // 0.1 sin(2 pi t / 2)
  EXPECT_NEAR(row[6], angle, 5e-6);
  // The flap's centre turned by that angle about its pivot.
  const isph::Vec<2> r = flap0 - isph::Vec<2>(0.81, 0.1);
  EXPECT_NEAR(row[4], 0.81 + std::cos(angle) * r[0] - std::sin(angle) * r[1], 5e-6);
  EXPECT_NEAR(row[5], 0.1 + std::sin(angle) * r[0] + std::cos(angle) * r[1], 5e-6);
  std::ifstream f(dir / "metrics.csv");
  std::string header;
  std::getline(f, header);
  EXPECT_EQ(header, "time,piston_x,piston_y,piston_rotation,flap_x,flap_y,flap_rotation");
  std::vector<app::CsvDescription> described;
  log.describe(described);
  ASSERT_EQ(described.size(), 1u); // metrics.csv, no summary without a structure
  EXPECT_EQ(described[0].units.back(), "rad");
}

TEST(MetricsOff, NoStructureAndNothingMovingWritesNoMetrics) {
  auto sc = scene::parse_scene(R"(
dimension: 2
dx: 0.01
bodies:
  - {kind: container, inner: {lo: [0, 0], hi: [0.5, 0.4]}}
  - {kind: water, box: {lo: [0, 0], hi: [0.3, 0.2]}}
time: {end: 0.1}
)",
                               "still");
  isph::Simulation<2> sim{sc.config, scene::seed_particles<2>(sc)};
  app::RunView<2> view{sim};
  const auto dir = fresh_dir();
  app::MetricsLog<2> log{sc, dir, view};
  log.frame(0.1);
  EXPECT_FALSE(std::filesystem::exists(dir / "metrics.csv"));
  std::filesystem::remove_all(dir);
}
