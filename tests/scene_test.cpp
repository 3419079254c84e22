// Scene input: every fault names the file, the line and the key; overrides apply before
// validation; the lattice seeding tiles regions without overlap.
#include "isph/waves/wave_theory.hpp"
#include "scene.hpp"
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <gtest/gtest.h>

namespace {

const char* good = R"(dimension: 2
dx: 0.01
bodies:
  - {kind: container, inner: {lo: [0, 0], hi: [0.5, 0.3]}}
  - {kind: water, box: {lo: [0, 0], hi: [0.2, 0.2]}}
time: {end: 0.5}
)";

std::string error_of(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    scene::parse_scene(yaml, "s.yaml", sets);
  } catch (const scene::SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(Scene, GoodSceneParses) {
  auto s = scene::parse_scene(good, "s.yaml");
  EXPECT_EQ(s.config.dim, 2);
  EXPECT_DOUBLE_EQ(s.config.time.end, 0.5);
  ASSERT_EQ(s.bodies.size(), 2u);
}

TEST(Scene, UnknownKeyNamesLineAndKey) {
  const auto e = error_of(std::string(good) + "pressure: {solvr: cg}\n");
  EXPECT_NE(e.find("s.yaml:7"), std::string::npos) << e;
  EXPECT_NE(e.find("pressure.solvr"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
}

// The PPE's old stopping key (a relative residual) is refused with what replaced it, not taken
// silently as a density change of another size.
TEST(Scene, OldPressureToleranceKeyNamesItsReplacement) {
  const auto e = error_of(std::string(good) + "pressure: {tolerance: 1.0e-6}\n");
  EXPECT_NE(e.find("s.yaml:7"), std::string::npos) << e;
  EXPECT_NE(e.find("pressure.tolerance"), std::string::npos) << e;
  EXPECT_NE(e.find("pressure.density_error"), std::string::npos) << e;
  EXPECT_EQ(error_of(std::string(good) + "pressure: {density_error: 1.0e-6}\n"), "");
  EXPECT_NE(
      error_of(std::string(good) + "pressure: {density_error: 0}\n").find("pressure.density_error"),
      std::string::npos);
}

TEST(Scene, WrongTypeNamesKey) {
  const auto e = error_of(std::string(good) + "h_over_dx: lots\n");
  EXPECT_NE(e.find("s.yaml:7"), std::string::npos) << e;
  EXPECT_NE(e.find("h_over_dx"), std::string::npos) << e;
  EXPECT_NE(e.find("expected a number"), std::string::npos) << e;
}

TEST(Scene, ImpossibleValuesRejected) {
  EXPECT_NE(error_of(good, {"dx=-1"}).find("dx"), std::string::npos);
  EXPECT_NE(error_of(good, {"pressure.gamma=2"}).find("pressure.gamma"), std::string::npos);
  EXPECT_NE(error_of(good, {"materials.water.density=-5"}).find("density"), std::string::npos);
  EXPECT_NE(error_of(good, {"dimension=4"}).find("dimension"), std::string::npos);
  EXPECT_NE(error_of(good, {"pressure.solver=magic"}).find("not one of"), std::string::npos);
  EXPECT_NE(error_of("dimension: 2\ndx: 0.1\n").find("bodies"), std::string::npos);
  EXPECT_NE(error_of("").find("empty"), std::string::npos);
  EXPECT_NE(error_of("dimension: [2\n").find("not valid YAML"), std::string::npos);
}

TEST(Scene, KeysAndValuesOfAnyShapeAreSceneErrors) {
  // Found by fuzzing (tests/fuzz/scene_fuzz.cpp): a key that is a list ended the process with
  // yaml-cpp's conversion exception.
  const auto e = error_of(std::string(good) + "? [a, b]\n: 1\n");
  EXPECT_NE(e.find("s.yaml:7"), std::string::npos) << e;
  EXPECT_NE(e.find("a key must be a plain name"), std::string::npos) << e;
  EXPECT_NE(error_of(std::string(good) + "turbulence: {cs: {a: 1}}\n"), "");
  const auto twice = error_of(std::string(good) + "dx: 0.02\n");
  EXPECT_NE(twice.find("key 'dx': given twice"), std::string::npos) << twice;
  EXPECT_NE(error_of("dimension: 2\ndx: 0.01\nbodies: {a: 1}\ntime: {end: 1}\n"), "");
}

TEST(Scene, OutOfRangeValuesRejectedBeforeAnyWork) {
  const auto has = [](const std::string& e, const char* what) {
    return e.find(what) != std::string::npos;
  };
  EXPECT_TRUE(has(error_of(good, {"materials.soil.friction_angle=90"}), "friction_angle"))
      << "90 deg";
  EXPECT_TRUE(has(error_of(good, {"materials.soil.density=0"}), "materials.soil.density"));
  EXPECT_TRUE(has(error_of(good, {"materials.structure.density=-2800"}), "structure.density"));
  EXPECT_TRUE(has(error_of(good, {"dx=2"}), "larger than the domain"));
  // 0.5 m x 0.3 m at 1e-6 m: 1.5e11 nodes; the bound is the bodies' extent without `domain`.
  const auto tiny = error_of(good, {"dx=1e-6"});
  EXPECT_TRUE(has(tiny, "4e9 particles")) << tiny;
  EXPECT_EQ(error_of(good, {"dx=2e-4"}), ""); // 3.8e6 nodes: fine
  // Gravity allows at most time.force sqrt(h / g) = 0.05 sqrt(0.01 / 9.81) = 1.6e-3 s here.
  const auto floor = error_of(good, {"time.dt_min=2e-3", "time.dt_max=0.02"});
  EXPECT_TRUE(has(floor, "time.dt_min")) << floor;
  EXPECT_TRUE(has(floor, "every step would stop the run")) << floor;
  EXPECT_EQ(error_of(good, {"time.dt_min=1e-3", "time.dt_max=0.02"}), "");
  const auto out = error_of(good, {"time.dt_min=1e-3", "time.output_interval=1.5e-3"});
  EXPECT_TRUE(has(out, "time.output_interval")) << out;
}

TEST(Scene, TheValidatorsVerdictPointsAtTheKeysLine) {
  // The values are checked once, by isph::validate; the scene reader points at the line of the
  // key it names, or of the nearest map the scene gives when the key took its default.
  const auto angle = error_of(std::string(good) + "materials:\n  soil: {friction_angle: 95}\n");
  EXPECT_NE(angle.find("s.yaml:8:26: key 'materials.soil.friction_angle': must lie in [0, 90)"),
            std::string::npos)
      << angle;
  const auto cap = error_of(std::string(good) + "materials:\n  soil: {viscosity: 5000}\n");
  EXPECT_NE(cap.find("s.yaml:8:9: key 'materials.soil.viscosity_max': must be at least"),
            std::string::npos)
      << cap;
  const auto cfl = error_of(good, {"time.cfl=2"});
  EXPECT_NE(cfl.find("--set time.cfl: key 'time.cfl'"), std::string::npos) << cfl;
}

TEST(Scene, ProbesAreReadAndEachFaultNamesItsKeyAndLine) {
  const std::string probes = std::string(good) + R"(probes:
  interval: 0.01
  response_time: 0.005
  pressure:
    - {name: p1, at: [0.5, 0.05], size: 0.02, normal: [-1, 0]}
  velocity:
    - {name: u1, at: [0.1, 0.1]}
  gauges:
    - {name: h1, at: [0.1]}
  loads:
    - {name: wall, body: 0, region: {lo: [0.5, 0], hi: [0.6, 0.3]}, about: [0.5, 0]}
)";
  const auto s = scene::parse_scene(probes, "s.yaml");
  ASSERT_EQ(s.probes.pressure.size(), 1u);
  EXPECT_DOUBLE_EQ(s.probes.pressure[0].size, 0.02);
  EXPECT_DOUBLE_EQ(s.probes.pressure[0].normal[0], -1.0);
  EXPECT_DOUBLE_EQ(s.probes.gauges[0].at[0], 0.1);
  EXPECT_TRUE(s.probes.loads[0].region);
  EXPECT_DOUBLE_EQ(s.probes.interval, 0.01);
  EXPECT_DOUBLE_EQ(s.probes.response_time, 0.005);
  std::string no_normal = probes;
  no_normal.replace(no_normal.find(", normal: [-1, 0]"), 17, "");
  const auto size = error_of(no_normal);
  EXPECT_NE(size.find("s.yaml:11:7: key"), std::string::npos) << size;
  EXPECT_NE(size.find("probes.pressure.0.normal': a sensor with a size needs the wall's unit "
                      "normal"),
            std::string::npos)
      << size;
  const std::pair<const char*, const char*> faults[] = {
      {"probes.velocity.0.name=p1", "probes.velocity.0.name': 'p1' is used twice"},
      {"probes.velocity.0.at=[3, 0.1]", "probes.velocity.0.at': lies outside the domain"},
      {"probes.loads.0.body=7",
       "probes.loads.0.body': 7 is not a body of the scene (bodies 0 to 1)"},
      {"probes.loads.0.body=paddle",
       "probes.loads.0.body': neither a body's index (from 0) nor a body's name"},
      {"probes.gauges.0.where=1", "probes.gauges.0.where': unknown key"},
      {"probes.gauges.0.at=[0.1, 0.2]", "probes.gauges.0.at': expected a list of 1 numbers"},
      {"probes.interval=-1", "probes.interval': must not be negative"},
      {"probes.response_time=-1", "probes.response_time': must not be negative"}};
  for (const auto& [set, message] : faults) {
    const auto e = error_of(probes, {set});
    EXPECT_NE(e.find(message), std::string::npos) << set << ": " << e;
  }
}

TEST(Scene, TheSpacingOfARunsSceneIsReadWithoutItsBodies) {
  const auto dir = std::filesystem::temp_directory_path() / "isph-scene-dx";
  std::filesystem::create_directories(dir);
  // A run's scene.yaml names meshes beside the original scene, not beside the run.
  std::ofstream(dir / "scene.yaml") << "dimension: 2\ndx: 0.0125\nbodies:\n"
                                       "  - {kind: structure, mesh: {file: elsewhere.stl}}\n";
  EXPECT_EQ(scene::scene_dx(dir / "scene.yaml"), 0.0125);
  EXPECT_EQ(scene::scene_dx(dir / "missing.yaml"), std::nullopt);
  std::ofstream(dir / "bad.yaml") << "dimension: 2\ndx: -1\n";
  try {
    scene::scene_dx(dir / "bad.yaml");
    ADD_FAILURE() << "a negative dx was taken";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:2:5: key 'dx': must be positive"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(Scene, OverridesApplyAndAreNamed) {
  auto s = scene::parse_scene(
      good, "s.yaml", {"time.end=2", "bodies.1.velocity=[1, 0]", "pressure.solver=cholmod"});
  EXPECT_DOUBLE_EQ(s.config.time.end, 2.0);
  EXPECT_DOUBLE_EQ(s.bodies[1].velocity[0], 1.0);
  EXPECT_EQ(s.config.pressure.solver, isph::LinearSolver::Cholmod);
  EXPECT_NE(error_of(good, {"time.end=soon"}).find("--set time.end"), std::string::npos);
  EXPECT_NE(error_of(good, {"novalue"}).find("key.path=value"), std::string::npos);
}

TEST(Scene, SeedingTilesWithoutOverlap) {
  auto s = scene::parse_scene(good, "s.yaml");
  auto P = scene::seed_particles<2>(s);
  std::size_t water = 0, wall = 0;
  for (auto ph : P.phase)
    (ph == isph::Phase::Water ? water : wall)++;
  EXPECT_EQ(water, 20u * 20u); // 0.2 x 0.2 at dx = 0.01
  // Three wall layers cover the quintic's support 3h = 3 dx: (50 + 6) x 3 floor + 2 x 3 x 30 sides.
  EXPECT_EQ(wall, 56u * 3u + 2u * 3u * 30u);
  double closest = 1e9;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (std::size_t j = i + 1; j < P.size(); ++j)
      closest = std::min(closest, (P.x[i] - P.x[j]).norm());
  EXPECT_NEAR(closest, 0.01, 1e-12);
}

} // namespace

// The reader walks the settings' declarations: every key of the tables, given a value of its
// own, reaches its member (and reads back as given).
TEST(Scene, EveryDeclaredKeyIsReadIntoItsMember) {
  const auto other_value = [](const auto& st, const auto& defaults) -> std::string {
    using Type = isph::SettingType;
    if (st.type == Type::Word) {
      const auto words = st.words();
      return words.back() != st.text(defaults) ? words.back() : words.front();
    }
    if (st.type == Type::Flag) return st.get(defaults) != 0.0 ? "false" : "true";
    const double d = st.get(defaults);
    double v = d != 0.0 ? 1.5 * d : 0.5;
    if (!st.bounds.holds(v)) v = 0.5 * (d + st.bounds.hi);
    if (st.type == Type::Integer) v = std::round(v);
    return isph::number_text(v);
  };
  const auto scene_with = [&](const std::string& set) {
    // pressure.preconditioner's other word (jacobi) goes with cg; render needs its range.
    return scene::parse_scene(std::string(good) + "render: {enabled: false, range: [0, 1]}\n",
                              "s.yaml", {set});
  };
  int read = 0;
  const isph::SimulationConfig c0;
  for (const auto& st : isph::simulation_settings()) {
    if (st.key == "dimension") continue; // a 3D scene needs 3D boxes: Scene.* read it
    const auto v = other_value(st, c0);
    ASSERT_NE(v, st.text(c0)) << st.key;
    const auto sc = scene_with(fmt::format("{}={}", st.key, v));
    EXPECT_EQ(st.text(sc.config), v) << st.key;
    ++read;
  }
  const scene::Scene s0;
  for (const auto& st : scene::scene_settings()) {
    const auto v = other_value(st, s0);
    const auto sc = scene_with(fmt::format("{}={}", st.key, v));
    EXPECT_EQ(st.text(sc), v) << st.key;
    ++read;
  }
  const isph::ProbeSettings p0;
  for (const auto& st : isph::probe_settings()) {
    const auto v = other_value(st, p0);
    const auto sc = scene_with(fmt::format("{}={}", st.key, v));
    EXPECT_EQ(st.text(sc.probes), v) << st.key;
    ++read;
  }
  EXPECT_EQ(read, isph::simulation_settings().size() - 1 + scene::scene_settings().size() +
                      isph::probe_settings().size()); // all but dimension
}

// The messages of a bad value, whole: where, which key, the rule and why.
TEST(Scene, ABadValueIsToldWhereWhichKeyAndTheRule) {
  EXPECT_EQ(error_of(good, {"pressure.gamma=2"}),
            "--set pressure.gamma: key 'pressure.gamma': must lie in [0, 1] (Eq. 18)");
  EXPECT_EQ(error_of(std::string(good) + "contact: {period_steps: 2}\n"),
            "s.yaml:7:25: key 'contact.period_steps': must be at least 5 (a shorter contact is "
            "not resolved)");
  EXPECT_EQ(error_of(std::string(good) + "checkpoint: {every_steps: -3}\n"),
            "s.yaml:7:27: key 'checkpoint.every_steps': must not be negative (0: off)");
  EXPECT_EQ(error_of(good, {"render.width=10"}),
            "--set render.width: key 'render.width': must lie in [64, 8192] px");
  EXPECT_EQ(error_of(good, {"neighbours.reorder_every=1.5"}),
            "--set neighbours.reorder_every: key 'neighbours.reorder_every': expected an integer");
  EXPECT_EQ(error_of(good, {"kernel=cubic"}),
            "--set kernel: key 'kernel': 'cubic' is not one of: quintic, wendland");
  EXPECT_EQ(error_of(std::string(good) + "shifting: {enabled: 3}\n"),
            "s.yaml:7:21: key 'shifting.enabled': expected true or false");
  EXPECT_EQ(error_of(std::string(good) + "time: {end: 1}\n"),
            "s.yaml:7:1: key 'time': given twice");
  EXPECT_EQ(error_of(std::string(good) + "shifting: {strength: 1}\n"),
            "s.yaml:7:12: key 'shifting.strength': unknown key (allowed here: enabled, "
            "coefficient, tensile, max_over_dx)");
  EXPECT_EQ(error_of("dimension: 2\nbodies: []\n"),
            "s.yaml:1:1: key 'dx': missing (the particle spacing, in m)");
}

TEST(Scene, RenderBlockChoosesSurfacesAndWalls) {
  auto s =
      scene::parse_scene(std::string(good) + "render: {surfaces: false, walls: true}\n", "s.yaml");
  EXPECT_TRUE(s.render.enabled);
  EXPECT_FALSE(s.render.surfaces);
  EXPECT_EQ(s.render.walls, 1);
  s = scene::parse_scene(std::string(good) + "render: {}\n", "s.yaml");
  EXPECT_TRUE(s.render.surfaces); // 3D surfaces by default
  EXPECT_EQ(s.render.walls, -1);  // walls drawn in 2D, hidden in 3D
  const auto e = error_of(std::string(good) + "render: {walls: sometimes}\n");
  EXPECT_NE(e.find("s.yaml:7"), std::string::npos) << e;
  EXPECT_NE(e.find("render.walls"), std::string::npos) << e;
}

namespace {

const char* paddle = R"(dimension: 2
dx: 0.01
bodies:
  - {kind: container, inner: {lo: [0, 0], hi: [1.0, 0.3]}}
  - name: paddle
    kind: wall
    box: {lo: [0.05, 0], hi: [0.09, 0.25]}
    motion: prescribed
    prescribed:
      x: {sine: {amplitude: 0.02, period: 1.0, ramp: 2.0}}
  - {kind: water, box: {lo: [0.09, 0], hi: [1.0, 0.2]}}
time: {end: 0.5}
)";

TEST(Scene, PrescribedMotionIsRead) {
  const auto s = scene::parse_scene(paddle, "s.yaml");
  ASSERT_EQ(s.config.prescribed.size(), 1u);
  const auto& m = s.config.prescribed[0];
  EXPECT_EQ(m.body, 1);
  EXPECT_NEAR(m.position[0].at(3.25).value, 0.02, 1e-12); // past the ramp, at a crest
  EXPECT_FALSE(m.position[1].moves());
  EXPECT_FALSE(m.angle.moves());
}

TEST(Scene, PrescribedMotionFaultsNameTheirKey) {
  const std::string motion = "    motion: prescribed\n", block = "    prescribed:\n";
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string y = paddle;
    const auto at = y.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return y.replace(at, from.size(), to);
  };
  const std::vector<std::pair<std::string, std::string>> faults{
      {with("period: 1.0", "period: 0"), "s.yaml:10:43: key 'bodies.1.prescribed.x.sine.period': "
                                         "must be > 0"},
      {with("ramp: 2.0", "ramp: -1"), "key 'bodies.1.prescribed.x.sine.ramp': must be >= 0"},
      {with("{sine: {amplitude: 0.02, period: 1.0, ramp: 2.0}}", "{sine: {period: 1.0}}"),
       "'bodies.1.prescribed.x.sine': a sine needs 'amplitude' and 'period'"},
      {with("{sine: {amplitude: 0.02, period: 1.0, ramp: 2.0}}", "{table: [[0, 0], [0, 1]]}"),
       "'bodies.1.prescribed.x.table': row 2: the times must increase strictly"},
      {with("{sine: {amplitude: 0.02, period: 1.0, ramp: 2.0}}",
            "{sine: {amplitude: 1, period: 1}, table: [[0, 0], [1, 1]]}"),
       "'bodies.1.prescribed.x': give one of 'sine', 'table' or 'file'"},
      {with("{sine: {amplitude: 0.02, period: 1.0, ramp: 2.0}}",
            "{file: {path: none.csv, value: 2}}"),
       "'bodies.1.prescribed.x.file.path': cannot read"},
      {with("      x: {sine", "      z: {sine"), "'bodies.1.prescribed.z': unknown key"},
      {with("      x: {sine: {amplitude: 0.02, period: 1.0, ramp: 2.0}}",
            "      angle: {sine: "
            "{amplitude: 0.1, period: 1}}"),
       "'bodies.1.prescribed.about': a rotation needs 'about'"},
      {with(motion, ""), "'bodies.1.prescribed': given without 'motion: prescribed'"},
      {with(block + "      x: {sine: {amplitude: 0.02, period: 1.0, ramp: 2.0}}\n", ""),
       "'bodies.1.prescribed': missing: 'motion: prescribed' needs its 'prescribed:' block"},
      {with("motion: prescribed", "motion: free"), "'bodies.1.motion': a structure is fixed, free "
                                                   "or prescribed; a wall or a container fixed or "
                                                   "prescribed"},
      {with("kind: wall", "kind: water"), "'bodies.1.motion': a structure is fixed, free"}};
  for (const auto& [yaml, message] : faults) {
    const auto e = error_of(yaml);
    EXPECT_NE(e.find(message), std::string::npos) << message << "\n got: " << e;
  }
}

// A measured paddle trajectory as laboratories write them: lines of text, a header whose names
// have spaces, columns separated by spaces, CR LF line ends; the run's t = 0 at the file's
// `start`, the values in cm. And the same as a CSV, its columns by name.
TEST(Scene, PrescribedMotionFromAFile) {
  const auto dir = std::filesystem::temp_directory_path() / "isph-scene-motion";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "paddle.txt") << "\t\tFdbk.txt\r\nWave-Paddle Trajectories\r\n\r\n"
                                       "Time       Case A     Case B\r\n"
                                       "258.00     -14.51     -14.48\r\n"
                                       "258.50     -14.51     -14.48\r\n"
                                       "259.00     -10.00     -12.00\r\n"
                                       "259.50      -4.00     -10.00\r\n";
  std::ofstream(dir / "paddle.csv") << "# a comment\nt,x_m\n0,0\n0.5,0.01\n1.0,0.03\n";
  const auto scene_with = [&](const std::string& signal) {
    std::string y = paddle;
    const std::string sine = "{sine: {amplitude: 0.02, period: 1.0, ramp: 2.0}}";
    y.replace(y.find(sine), sine.size(), signal);
    std::ofstream(dir / "s.yaml") << y;
    return scene::load_scene(dir / "s.yaml");
  };
  auto s = scene_with("{file: {path: paddle.txt, time: 1, value: 2, start: 258, scale: 0.01}}");
  const auto& x = s.config.prescribed.at(0).position[0];
  EXPECT_NEAR(x.at(1.0).value, -0.10, 1e-12);
  EXPECT_NEAR(x.at(1.5).value, -0.04, 1e-12);
  EXPECT_EQ(x.end(), 1.5);
  EXPECT_TRUE(s.warnings.empty()); // the file outlasts time.end = 0.5
  s = scene_with("{file: {path: paddle.csv, time: t, value: x_m}}");
  EXPECT_NEAR(s.config.prescribed.at(0).position[0].at(0.5).value, 0.01, 1e-12);
  try {
    scene_with("{file: {path: paddle.csv, time: t, value: x}}");
    ADD_FAILURE() << "a missing column was taken";
  } catch (const scene::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("has no column 'x' (its header: 't', 'x_m')"),
              std::string::npos)
        << e.what();
  }
  s = scene_with("{table: [[0, 0], [0.2, 0.01]]}");
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("a table ends at t = 0.2 s, before time.end = 0.5 s"),
            std::string::npos)
      << s.warnings[0];
  std::filesystem::remove_all(dir);
}

} // namespace

namespace {

const char* flume = R"(dimension: 2
dx: 0.01
bodies:
  - {kind: container, inner: {lo: [0, 0], hi: [6.0, 0.6]}}
  - {kind: water, box: {lo: [0.2, 0], hi: [6.0, 0.3]}}
wavemaker:
  paddle: {lo: [0.16, 0], hi: [0.2, 0.5]}
  wave: regular
  height: 0.05
  period: 1.2
damping:
  - {from: 4.0, to: 6.0, strength: 20}
time: {end: 0.5}
)";

/// Scene text `yaml` with its first `from` replaced by `to` (a test fails where there is none).
std::string edited(std::string yaml, const std::string& from, const std::string& to) {
  const auto at = yaml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return yaml.replace(at, from.size(), to);
}

std::string flume_with(const std::string& from, const std::string& to) {
  return edited(flume, from, to);
}

// The wavemaker makes its paddle (a wall body after the scene's) and its motion from the wave:
// Biesel's piston stroke for H = 0.05 m, T = 1.2 s over the water's 0.3 m (kd = 1.0647,
// H / S = 1.0404: S = 0.04806 m), and says so.
TEST(Scene, WavemakerMakesItsPaddleFromTheWave) {
  const auto s = scene::parse_scene(flume, "s.yaml");
  ASSERT_EQ(s.bodies.size(), 3u);
  EXPECT_EQ(s.bodies[2].name, "wavemaker");
  EXPECT_EQ(s.bodies[2].kind, scene::Body::Kind::Wall);
  ASSERT_EQ(s.config.prescribed.size(), 1u);
  const auto& m = s.config.prescribed[0];
  EXPECT_EQ(m.body, 2);
  const double crest = m.position[0].at(2.4 + 0.3).value; // after the ramp, a quarter period on
  EXPECT_NEAR(crest, 0.5 * 0.05 / 1.04045, 2e-5);
  ASSERT_EQ(s.notes.size(), 1u);
  EXPECT_NE(s.notes[0].find("L = 1.77 m"), std::string::npos) << s.notes[0];
  EXPECT_NE(s.notes[0].find("stroke of 0.04806 m"), std::string::npos) << s.notes[0];
  EXPECT_TRUE(s.warnings.empty());
  ASSERT_EQ(s.config.damping.size(), 1u);
  EXPECT_EQ(s.config.damping[0].to, 6.0);
}

// order: 2 adds Madsen's second harmonic to the piston's motion, X2 sin(2 omega t) on the same
// ramp, and says so.
TEST(Scene, SecondOrderWavemakerAddsMadsensHarmonic) {
  const auto s = scene::parse_scene(flume_with("period: 1.2", "period: 1.2\n  order: 2"), "s.yaml");
  const auto& x = s.config.prescribed.at(0).position[0];
  const double k = isph::wavenumber(1.2, 0.3, 9.81),
               X2 = isph::madsen_second_harmonic(0.05, k, 0.3);
  ASSERT_GT(X2, 1e-4);
  const double eighth =
      2.4 + 0.15; // after the ramp: sin(omega t) = 1 / sqrt(2), sin(2 omega t) = 1
  EXPECT_NEAR(x.at(eighth).value, 0.5 * 0.05 / 1.04045 * std::sqrt(0.5) + X2, 2e-5);
  EXPECT_NEAR(x.at(2.4 + 0.6).value, 0.0, 1e-12); // both harmonics cross zero at half a period
  EXPECT_NE(s.notes.at(0).find("plus Madsen's second harmonic of 0.0001073 m"), std::string::npos)
      << s.notes[0];
}

// A probe names its body by index or by name: the wavemaker's paddle is `wavemaker`.
TEST(Scene, ProbesNameTheirBodyByIndexOrName) {
  const auto s = scene::parse_scene(std::string(flume) + R"(probes:
  bodies: [{name: paddle, body: wavemaker}, {name: water, body: 1}]
  loads: [{name: push, body: wavemaker}]
)",
                                    "s.yaml");
  ASSERT_EQ(s.probes.bodies.size(), 2u);
  EXPECT_EQ(s.probes.bodies[0].body, 2);
  EXPECT_EQ(s.probes.bodies[1].body, 1);
  EXPECT_EQ(s.probes.loads.at(0).body, 2);
}

TEST(Scene, SolitaryWavemakerFollowsGoring) {
  const auto s = scene::parse_scene(flume_with("  wave: regular\n  height: 0.05\n  period: 1.2\n",
                                               "  wave: solitary\n  height: 0.06\n"),
                                    "s.yaml");
  const auto& x = s.config.prescribed.at(0).position[0];
  EXPECT_NEAR(x.at(x.end()).value, std::sqrt(16 * 0.06 * 0.3 / 3), 1e-3);
  EXPECT_NE(s.notes.at(0).find("c = 1.879 m/s"), std::string::npos) << s.notes[0];
}

TEST(Scene, WavemakerWarnsWhereItsWavesBreakOrLeaveTheTheory) {
  auto s = scene::parse_scene(flume_with("height: 0.05", "height: 0.2"), "s.yaml");
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_NE(s.warnings[0].find("above Miche's limit"), std::string::npos) << s.warnings[0];
  s = scene::parse_scene(flume_with("period: 1.2", "period: 6"), "s.yaml");
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_NE(s.warnings[0].find("Ursell number"), std::string::npos) << s.warnings[0];
  s = scene::parse_scene(flume_with("period: 1.2", "period: 1.2\n  depth: 0.4"), "s.yaml");
  ASSERT_FALSE(s.warnings.empty());
  EXPECT_NE(s.warnings[0].find("the water in front of the paddle is 0.3 m deep"), std::string::npos)
      << s.warnings[0];
}

TEST(Scene, WavemakerRefusesImpossibleSetUps) {
  const std::vector<std::pair<std::string, std::string>> faults{
      {flume_with("height: 0.05", "height: 0"), "key 'wavemaker.height': must be > 0 (m)"},
      {flume_with("  period: 1.2\n", ""), "'wavemaker.period': missing: a regular wave needs it"},
      {flume_with("  wave: regular", "  kind: flap\n  wave: solitary"),
       "'wavemaker.wave': a flap makes regular waves"},
      {flume_with("period: 1.2", "period: 1.2\n  file: {path: x.csv, value: 2}"),
       "'wavemaker.file': not a key of a regular wave"},
      {flume_with("period: 1.2", "period: 1.2\n  order: 3"),
       "'wavemaker.order': must be 1 (Biesel's linear motion) or 2"},
      {flume_with("  wave: regular", "  kind: flap\n  order: 2\n  wave: regular"),
       "'wavemaker.order': second-order generation (Madsen 1971) is a piston's"},
      {flume_with("  wave: regular\n  height: 0.05\n  period: 1.2\n",
                  "  wave: solitary\n  height: 0.05\n  order: 2\n"),
       "'wavemaker.order': not a key of a solitary wave"},
      {flume_with("hi: [6.0, 0.3]", "hi: [0.23, 0.3]"),
       "'wavemaker': the paddle's stroke 0.04806 m is longer than the water in front of it (0.03 "
       "m)"},
      {flume_with("paddle: {lo: [0.16, 0]", "paddle: {lo: [0.02, 0]"),
       "'wavemaker.paddle': the paddle goes 0.02403 m back, but its container's wall is 0.02 m "
       "behind it"},
      {flume_with("  wave: regular\n  height: 0.05\n  period: 1.2\n", "  wave: file\n"),
       "'wavemaker.file': missing"},
      {flume_with("period: 1.2", "period: 1.0e300"),
       "'wavemaker': linear theory gives no finite stroke for H = 0.05 m, T = 1e+300 s"},
      {flume_with("  wave: regular\n  height: 0.05\n  period: 1.2\n",
                  "  wave: solitary\n  height: 1.0e300\n"),
       "'wavemaker': Goring's path has no finite stroke for H = 1e+300 m"},
      {flume_with("dx: 0.01\n", "dx: 0.01\ngravity: [0, 0]\n"),
       "'wavemaker': a wavemaker needs gravity"},
      {flume_with("{kind: water,", "{name: wavemaker, kind: water,"),
       "'wavemaker': bodies.1 is named 'wavemaker', the name of the paddle this block makes"},
      {edited(flume_with("{kind: water,", "{name: tank, kind: water,"), "{kind: container,",
              "{name: tank, kind: container,"),
       "s.yaml:5:12: key 'bodies.1.name': 'tank' is bodies.0's name too"},
      {flume_with("{kind: water,", "{name: body0, kind: water,"),
       "'bodies.1.name': 'body0' is bodies.0's name too: give each body a name of its own"},
      {flume_with("{kind: container,", "{name: \"a b\", kind: container,"),
       "'bodies.0.name': 'a b' is empty or has a comma, quote or space"},
      {flume_with("strength: 20", "strength: 0"), "key 'damping.0.strength': must be > 0"},
      {flume_with("to: 6.0", "to: 4.0"), "key 'damping.0.to': must differ from 'from'"},
      {flume_with("{from: 4.0", "{axis: z, from: 4.0"),
       "'damping.0.axis': 'z' is not one of: x, y"}};
  for (const auto& [yaml, message] : faults) {
    const auto e = error_of(yaml);
    EXPECT_NE(e.find(message), std::string::npos) << message << "\n got: " << e;
  }
}

const char* beach_scene = R"(dimension: 2
dx: 0.02
bodies:
  - {kind: container, inner: {lo: [0, 0], hi: [3.0, 0.5]}}
  - {name: beach, kind: wall, beach: {start: 1.0, slope: "1:5"}}
  - {kind: water, box: {lo: [0, 0], hi: [3.0, 0.2]}}
time: {end: 0.5}
)";

std::string beach_with(const std::string& from, const std::string& to) {
  return edited(beach_scene, from, to);
}

// "A beach of slope s starting at x0" in the scene's words: the wall under the line rising from
// the floor at x0 to the container's end wall, and the water seeded over it only above the line
// (the solid under the wall's layers left empty); the same as its profile given point by point.
TEST(Scene, BeachIsAWallUnderASlopeFromItsStart) {
  auto s = scene::parse_scene(beach_scene, "s.yaml");
  ASSERT_TRUE(s.bodies[1].mesh.has_value());
  const auto box = geom::bounding_box(*s.bodies[1].mesh);
  EXPECT_DOUBLE_EQ(box.lo[0], 1.0);
  EXPECT_DOUBLE_EQ(box.hi[0], 3.06);  // into the container's end wall, three layers thick
  EXPECT_DOUBLE_EQ(box.hi[1], 0.412); // 2.06 m at 1:5
  const auto P = scene::seed_particles<2>(s);
  std::size_t water = 0, under = 0, beach = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double x = P.x[i][0], y = P.x[i][1], bed = std::max(0.0, (x - 1.0) / 5.0);
    if (P.body[i] == 2) {
      ++water;
      under += y < bed;
    }
    if (P.body[i] == 1) {
      ++beach;
      EXPECT_LE(y, bed + 1e-12) << x;
      EXPECT_GT(y, bed - 3 * 0.02 / std::cos(std::atan(0.2)) - 1e-9) << x; // three layers deep
    }
  }
  EXPECT_EQ(under, 0u);
  std::size_t expected = 0; // the lattice's nodes under 0.2 m and above the bed
  for (int i = 0; i < 150; ++i)
    for (int j = 0; j < 10; ++j)
      expected += (j + 0.5) * 0.02 > std::max(0.0, ((i + 0.5) * 0.02 - 1.0) / 5.0);
  EXPECT_EQ(water, expected);
  EXPECT_GT(beach, 0u);

  auto points = scene::parse_scene(
      beach_with("beach: {start: 1.0, slope: \"1:5\"}", "bed: [[1.0, 0], [3.06, 0.412]]"),
      "s.yaml");
  EXPECT_EQ(scene::seed_particles<2>(points).size(), P.size());
  auto number = scene::parse_scene(beach_with("\"1:5\"", "0.2"), "s.yaml");
  EXPECT_EQ(scene::seed_particles<2>(number).size(), P.size());
  // Steeper than the container is high: flat at its top from x = 2.25 on.
  auto steep = scene::parse_scene(beach_with("\"1:5\"", "\"2:5\""), "s.yaml");
  const auto top = geom::bounding_box(*steep.bodies[1].mesh);
  EXPECT_DOUBLE_EQ(top.hi[1], 0.5);
  EXPECT_DOUBLE_EQ(top.hi[0], 3.06);
}

// In 3D the profile runs along x, rises along z (against gravity) and spans the container across.
TEST(Scene, BedProfileSpansTheFlumeIn3D) {
  const auto s = scene::parse_scene(R"(dimension: 3
dx: 0.05
bodies:
  - {kind: container, inner: {lo: [0, 0, 0], hi: [2.0, 0.4, 0.6]}}
  - {name: bed, kind: wall, bed: [[0.5, 0], [1.5, 0.2], [2.0, 0.25]]}
  - {kind: water, box: {lo: [0, 0, 0], hi: [2.0, 0.4, 0.3]}}
time: {end: 0.5}
)",
                                    "s.yaml");
  const auto box = geom::bounding_box(*s.bodies[1].mesh);
  EXPECT_DOUBLE_EQ(box.hi[2], 0.25);
  EXPECT_LT(box.lo[1], 0.0);
  EXPECT_GT(box.hi[1], 0.4);
}

TEST(Scene, BedAndBeachFaultsNameTheirKeys) {
  const std::vector<std::pair<std::string, std::string>> faults{
      {beach_with("\"1:5\"", "\"1:0\""), "key 'bodies.1.beach.slope': must be a positive rise"},
      {beach_with("\"1:5\"", "steep"), "key 'bodies.1.beach.slope': expected a number"},
      {beach_with("\"1:5\"", "\"a:b\""), "'a:b' is not a slope"},
      {beach_with("\"1:5\"", "-0.1"), "key 'bodies.1.beach.slope': must be a positive rise"},
      {beach_with("start: 1.0, ", ""), "key 'bodies.1.beach.start': missing"},
      {beach_with("slope: \"1:5\"", "slope: 0.2, end: 0.5"),
       "key 'bodies.1.beach.end': the beach ends (x = 0.5) before it starts (1)"},
      {beach_with("slope: \"1:5\"", "slope: 0.2, toe: 1"), "'bodies.1.beach.toe': unknown key"},
      {beach_with("beach: {start: 1.0, slope: \"1:5\"}", "bed: [[1.0, 0], [0.5, 0.4]]"),
       "key 'bodies.1.bed.1': x must increase"},
      {beach_with("beach: {start: 1.0, slope: \"1:5\"}", "bed: [[1.0, 0]]"),
       "key 'bodies.1.bed': expected a list of two or more points"},
      {beach_with("kind: wall, beach", "kind: water, beach"),
       "key 'bodies.1.beach': a bed profile makes a wall or a soil body"},
      {beach_with("beach: {", "box: {lo: [0, 0], hi: [1, 1]}, beach: {"),
       "key 'bodies.1': give one of 'box', 'mesh', 'bed' or 'beach'"},
      {beach_with("  - {kind: container, inner: {lo: [0, 0], hi: [3.0, 0.5]}}\n", ""),
       "key 'bodies.0.beach.level': missing: without a container or a domain"},
      {beach_with("slope: \"1:5\"", "slope: 0.2, end: 1.0e9"),
       "key 'bodies.1.beach': the profile spans 1e+09 m, over 1e5 particle spacings"},
      {beach_with("\"1:5\"", "\"1:1e-300\""), "key 'bodies.1.beach': extruded profile:"},
      {beach_with("time:", "probes: {runup: [{name: R}]}\ntime:"),
       "key 'probes.runup.0.region': missing: the box {lo, hi}"},
      {beach_with("time:", "probes: {runup: [{name: R, region: {lo: [3, 0], hi: [2, 1]}}]}\ntime:"),
       "key 'probes.runup.0.region.hi': hi must exceed lo"}};
  for (const auto& [yaml, message] : faults) {
    const auto e = error_of(yaml);
    EXPECT_NE(e.find(message), std::string::npos) << message << "\n got: " << e;
  }
}

} // namespace
