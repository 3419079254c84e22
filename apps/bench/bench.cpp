/// \file bench.cpp
/// `isph-bench`: times the ISPH step on dam-break scenes (2D ~50k and ~400k particles, 3D ~200k,
/// and the 20k-particle 1 m x 2 m column of the peer comparison) and prints time per step split
/// into neighbour search, PPE assembly, PPE solve and the rest; particle-steps per second; PPE
/// iterations; peak memory. Case seed-2m times the seeding of about 2M particles from a closed mesh
/// of about 50k faces. Not a test: run by hand, figures go to docs/performance.md.
#include "geom/mesh_seed.hpp"
#include "isph/core/seconds_since.hpp"
#include "isph/linear/mpi_session.hpp"
#include "isph/parallel/distributed_particles.hpp"
#include "isph/scheme/time_loop.hpp"
#include "over_ranks.hpp"
#include "renderer.hpp"
#include "scene.hpp"
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <omp.h>
#include <sys/resource.h>

namespace {

/// A water column W x 2W in a tank 4W long, at about `particles` water particles.
std::string dam_break_scene(int dim, double particles, const std::string& solver) {
  const double W = 1.0;
  const double area = dim == 2 ? 2 * W * W : 2 * W * W * 0.2; // 3D: a 0.2 W thick slab
  const double dx = std::pow(area / particles, 1.0 / dim);
  if (dim == 2)
    return fmt::format(R"(
dimension: 2
dx: {}
bodies:
  - {{kind: container, inner: {{lo: [0, 0], hi: [{}, {}]}}}}
  - {{kind: water, box: {{lo: [0, 0], hi: [{}, {}]}}}}
time: {{end: 10, output_interval: 10}}
pressure: {{solver: {}}}
)",
                       dx, 4 * W, 2.5 * W, W, 2 * W, solver);
  return fmt::format(R"(
dimension: 3
dx: {}
bodies:
  - {{kind: container, inner: {{lo: [0, 0, 0], hi: [{}, {}, {}]}}}}
  - {{kind: water, box: {{lo: [0, 0, 0], hi: [{}, {}, {}]}}}}
time: {{end: 10, output_interval: 10}}
pressure: {{solver: {}}}
)",
                     dx, 4 * W, 0.2 * W, 2.5 * W, W, 0.2 * W, 2 * W, solver);
}

template <int D>
void bench(const std::string& name, const std::string& yaml, int steps, double sim_time,
           const std::vector<std::string>& overrides) {
  auto sc = scene::parse_scene(yaml, name, overrides);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  // Under mpiexec: each rank seeds the case alike and keeps its share (docs/parallel.md).
  auto P = isph::share_of_seeded(scene::seed_particles<D>(sc), MPI_COMM_WORLD);
  isph::Simulation<D> sim(sc.config, std::move(P), ranks > 1 ? MPI_COMM_WORLD : MPI_COMM_NULL);
  long water = 0;
  for (std::size_t i = 0; i < sim.owned(); ++i)
    water += sim.particles().phase[i] == isph::Phase::Water;
  MPI_Allreduce(MPI_IN_PLACE, &water, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  double nb = 0, as = 0, so = 0, rest = 0, wall = 0;
  long iters = 0, solves = 0, setups = 0, count = 0;
  double products = 0, dormant = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const double end = sim_time > 0 ? sim_time : std::numeric_limits<double>::infinity();
  isph::run_until<D>(sim, end, [&](const isph::StepStats& s) {
    nb += s.neighbour_seconds;
    as += s.ppe.assemble_seconds;
    so += s.ppe.solve_seconds;
    rest += s.other_seconds;
    wall += s.wall_seconds;
    iters += s.ppe.iterations;
    solves += s.ppe.solves;
    setups += s.ppe.amg_setups;
    products += s.ppe.matrix_products;
    dormant += static_cast<double>(s.dormant);
    ++count;
    return sim_time > 0 || count < steps ? isph::Continue::Yes : isph::Continue::Stop;
  });
  const double total = isph::seconds_since(t0);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double n = sim.ranks() ? static_cast<double>(sim.ranks()->total())
                               : static_cast<double>(sim.particles().size());
  if (rank != 0) return;
  const std::string threads = ranks > 1 ? fmt::format("{} ranks x {}", ranks, omp_get_max_threads())
                                        : fmt::format("{}", omp_get_max_threads());
  fmt::print("| {} | {} | {} | {} | {:.1f} % | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.2f} | {:.3g} "
             "| {:.1f} | "
             "{:.2f} | {:.3f} | {:.1f} | {} | {:.3g} s | {:.1f} s | {:.0f} |\n",
             name, threads, water, static_cast<long>(n), 100.0 * dormant / count / n,
             1e3 * wall / count, 1e3 * nb / count, 1e3 * as / count, 1e3 * so / count,
             1e3 * rest / count, n * count / total, double(iters) / count, double(solves) / count,
             double(setups) / count, products / count, count, sim.time(), total,
             ru.ru_maxrss / 1024.0);
  if (const auto* R = sim.ranks()) {
    const isph::HaloStats h = R->halo();
    fmt::print("\nrank 0 of {}: {} owned, {} ghosts from {} rank(s), {} copies sent, {:.0f} kB a "
               "refresh of every field; {} migrations in {} steps; {:.1f} ghost exchanges and "
               "{:.0f} kB sent a step (the ghost layer's, the PPE solver's own not counted)\n",
               ranks, sim.owned(), h.ghosts, h.neighbours, h.sent, 1e-3 * h.bytes_per_refresh,
               h.migrations, count, static_cast<double>(h.exchanges) / count,
               1e-3 * h.bytes_sent / count);
  }
  std::fflush(stdout);
}

/// Writes a binary STL of a UV sphere of radius r with `rings` latitude bands (4 r (r - 1) faces).
void write_sphere_stl(const std::filesystem::path& file, double r, int rings) {
  const int seg = 2 * rings;
  auto vertex = [&](int i, int j) -> std::array<float, 3> {
    if (i == 0 || i == rings) return {0.f, 0.f, float(i == 0 ? r : -r)}; // poles exactly shared
    const double t = std::numbers::pi * i / rings, p = 2 * std::numbers::pi * (j % seg) / seg;
    return {float(r * std::sin(t) * std::cos(p)), float(r * std::sin(t) * std::sin(p)),
            float(r * std::cos(t))};
  };
  std::vector<std::array<std::array<float, 3>, 3>> tri;
  for (int j = 0; j < seg; ++j)
    for (int i = 0; i < rings; ++i) {
      const auto a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1),
                 d = vertex(i, j + 1);
      if (i > 0) tri.push_back({a, b, d});
      if (i + 1 < rings) tri.push_back({d, b, c});
    }
  std::ofstream out(file, std::ios::binary);
  char header[80] = "isph-bench sphere";
  out.write(header, 80);
  const auto n = static_cast<std::uint32_t>(tri.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  const float normal[3] = {0, 0, 0};
  const std::uint16_t attr = 0;
  for (const auto& t : tri) {
    out.write(reinterpret_cast<const char*>(normal), 12);
    for (const auto& v : t)
      out.write(reinterpret_cast<const char*>(v.data()), 12);
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

/// Seeding throughput: a sphere mesh of ~50k faces filled with ~2M structure particles, through
/// the scene path (load, check and repair, fill, region claims).
void bench_seeding() {
  const auto dir = std::filesystem::temp_directory_path() / "isph-bench-seed";
  std::filesystem::create_directories(dir);
  const double r = 0.5, dx = std::cbrt(4.0 / 3.0 * std::numbers::pi * r * r * r / 2e6);
  write_sphere_stl(dir / "sphere.stl", r, 112);
  std::ofstream(dir / "scene.yaml") << fmt::format(R"(
dimension: 3
dx: {}
bodies:
  - {{kind: structure, mesh: {{file: sphere.stl}}}}
  - {{kind: water, box: {{lo: [0.6, 0.6, 0.6], hi: [0.7, 0.7, 0.7]}}}}
)",
                                                   dx);
  const auto t0 = std::chrono::steady_clock::now();
  auto sc = scene::load_scene(dir / "scene.yaml");
  const auto t1 = std::chrono::steady_clock::now();
  const auto P = scene::seed_particles<3>(sc);
  const auto t2 = std::chrono::steady_clock::now();
  // The lattice fill alone (AABB-tree scan lines), without the region claims and particle store.
  const auto nodes = geom::mesh_nodes(*sc.bodies[0].mesh, dx, 3);
  const auto t3 = std::chrono::steady_clock::now();
  const double load = std::chrono::duration<double>(t1 - t0).count();
  const double seed = std::chrono::duration<double>(t2 - t1).count();
  const double fill = std::chrono::duration<double>(t3 - t2).count();
  fmt::print("| seed-2m | {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {:.3g} | {:.3g} |\n",
             omp_get_max_threads(), sc.bodies[0].mesh->faces.size(), P.size(), load, seed, fill,
             P.size() / seed, P.size() / (load + seed));
}

/// Rendering throughput at 1280 x 720: a block of n particles (half water, half soil, a wall
/// floor), 3D (the water and soil as surfaces, then as shaded spheres; perspective) or 2D
/// (discs), drawn `frames` times.
void bench_render(const std::string& name, std::size_t n, bool three_d, int frames) {
  isph::FrameData f;
  const double side = three_d ? std::cbrt(double(n)) : std::sqrt(double(n));
  const int m = static_cast<int>(std::ceil(side));
  const double dx = 1.0 / m;
  for (int i = 0; i < m && f.x.size() < n; ++i)
    for (int j = 0; j < m && f.x.size() < n; ++j)
      for (int k = 0; k < (three_d ? m : 1) && f.x.size() < n; ++k) {
        f.x.push_back({(i + 0.5) * dx, (j + 0.5) * dx, three_d ? (k + 0.5) * dx : 0.0});
        const int up = three_d ? k : j;
        f.phase.push_back(up == 0 ? 1 : (up < m / 2 ? 2 : 0));
      }
  f.v.assign(f.x.size(), {0.5, 0, 0});
  f.p.assign(f.x.size(), 0.0);
  render::Style style;
  style.dx = dx;
  style.color = render::ColorBy::Velocity;
  render::Renderer r(style.width, style.height);
  const auto view = render::frame_view(f);
  for (const bool surfaces : three_d ? std::vector<bool>{true, false} : std::vector<bool>{false}) {
    style.surfaces = surfaces;
    r.draw(f, view, style); // the first frame compiles the shaders
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < frames; ++k)
      r.draw(f, view, style);
    const double s = isph::seconds_since(t0);
    fmt::print("| {} | {} | {} | {} | {}x{} | {:.1f} | {:.2f} |\n", name, omp_get_max_threads(),
               !three_d   ? "2D discs"
               : surfaces ? "3D surfaces"
                          : "3D spheres",
               f.x.size(), style.width, style.height, 1e3 * s / frames, frames / s);
  }
}

/// The water particle count of a dam-break case ("2d-20k" -> 20000), 0 for any other name.
double water_particles(const std::string& name) {
  static const std::map<std::string, double> cases{
      {"2d-20k", 2e4},  {"2d-50k", 5e4},  {"2d-80k", 8e4}, {"2d-320k", 3.2e5},
      {"2d-400k", 4e5}, {"3d-200k", 2e5}, {"3d-800k", 8e5}};
  const auto it = cases.find(name);
  return it == cases.end() ? 0.0 : it->second;
}

} // namespace

int main(int argc, char** argv) {
  CLI::App cli{"isph-bench: ISPH step timings on dam-break scenes"};
  std::vector<std::string> cases{"2d-50k", "2d-400k", "3d-200k"};
  int steps = 20, threads = 0;
  double sim_time = 0;
  std::string solver = "cg";
  std::vector<std::string> overrides;
  cli.add_option("--case", cases,
                 "Cases: 2d-20k, 2d-50k, 2d-80k, 2d-320k, 2d-400k, 3d-200k, 3d-800k, seed-2m, "
                 "render-100k, render-1m, render-2d-100k")
      ->capture_default_str();
  cli.add_option("--steps", steps, "Steps per case")->capture_default_str();
  cli.add_option("--time", sim_time, "Simulated time per case instead of --steps [s]");
  cli.add_option("--threads", threads, "OpenMP threads");
  int ranks = 1;
  cli.add_option("--ranks", ranks,
                 "Run over this many MPI ranks (started with mpiexec, one thread each)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--solver", solver, "PPE solver: cg, bicgstab, cholmod, umfpack")
      ->capture_default_str();
  cli.add_option("--set", overrides, "Scene override key.path=value (repeatable)");
  CLI11_PARSE(cli, argc, argv);
  if (ranks > 1 && !launch::under_mpiexec())
    return launch::exec_over_ranks(ranks, launch::arguments_without_ranks(argc, argv));
  if (threads > 0) omp_set_num_threads(threads);
  isph::start_mpi();
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    fmt::print(
        "| case | threads | water | particles | dormant | ms/step | neighbours | PPE assembly | "
        "PPE "
        "solve | rest | "
        "particle-steps/s | PPE it/step | PPE solves/step | AMG setups/step | PPE SpMV-eq/step | "
        "steps | simulated | wall time | peak MB |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  try {
    for (const auto& c : cases) {
      if (c == "seed-2m") {
        fmt::print("\n| case | threads | faces | particles | load + check [s] | seed [s] | "
                   "of which mesh fill [s] | particles/s (seed) | particles/s (load + seed) |\n"
                   "|---|---|---|---|---|---|---|---|---|\n");
        bench_seeding();
      } else if (c.rfind("render-", 0) == 0) {
        fmt::print("\n| case | threads | drawn as | particles | image | ms/frame | frames/s |\n"
                   "|---|---|---|---|---|---|---|\n");
        if (c == "render-100k")
          bench_render(c, 100000, true, 5);
        else if (c == "render-1m")
          bench_render(c, 1000000, true, 2);
        else if (c == "render-2d-100k")
          bench_render(c, 100000, false, 5);
        else {
          fmt::print(stderr, "isph-bench: unknown case '{}'\n", c);
          return 2;
        }
      } else if (const auto water = water_particles(c); water > 0) {
        if (c.rfind("3d-", 0) == 0)
          bench<3>(c, dam_break_scene(3, water, solver), steps, sim_time, overrides);
        else
          bench<2>(c, dam_break_scene(2, water, solver), steps, sim_time, overrides);
      } else {
        fmt::print(stderr, "isph-bench: unknown case '{}'\n", c);
        return 2;
      }
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "isph-bench: {}\n", e.what());
    return 1;
  }
}
