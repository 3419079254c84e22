// The off-screen renderer: headless OSMesa context, colours at known pixels, byte-identical
// output, clear errors on bad run directories.
#include "csv_table.hpp"
#include "legend.hpp"
#include "profile_line.hpp"
#include "render_run.hpp"
#include "renderer.hpp"
#include "structures.hpp"
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>

namespace {

namespace fs = std::filesystem;

/// Water filling [0, 1] x [0, 1] and wall particles filling [2, 3] x [0, 1], spacing 0.05.
isph::FrameData two_phase_frame() {
  isph::FrameData f;
  f.time = 0.25;
  const double dx = 0.05;
  for (int block = 0; block < 2; ++block)
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j) {
        f.x.push_back({2.0 * block + (i + 0.5) * dx, (j + 0.5) * dx, 0.0});
        f.v.push_back({0, 0, 0});
        f.p.push_back(0);
        f.phase.push_back(block); // 0 water, 1 wall
      }
  return f;
}

/// A 3D lattice block of n[0] x n[1] x n[2] particles of spacing dx from the origin, at rest;
/// phase(i, k) gives the phase of column i, layer k.
isph::FrameData lattice_block(std::array<int, 3> n, double dx, int (*phase)(int, int)) {
  isph::FrameData f;
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k) {
        f.x.push_back({(i + 0.5) * dx, (j + 0.5) * dx, (k + 0.5) * dx});
        f.phase.push_back(phase(i, k));
      }
  f.v.assign(f.x.size(), {0, 0, 0});
  f.p.assign(f.x.size(), 0);
  return f;
}

std::array<int, 3> pixel(const render::Image& img, int x, int y) {
  const auto* p = &img.rgb[3 * (std::size_t(y) * img.width + x)];
  return {p[0], p[1], p[2]};
}

/// A drawing style of width x height px for particles dx apart (phase colours unless set).
render::Style style(int width, int height, double dx) {
  render::Style s;
  s.width = width;
  s.height = height;
  s.dx = dx;
  return s;
}

/// Where a 2D drawing puts x: the plot area (the image less the legend band) shows `span` metres
/// across, centred on x = `centre`, at `scale` px per metre (y alike).
struct PlotAxis {
  int plot_w;
  double scale, centre;
  PlotAxis(const render::Style& s, double span, double at)
      : plot_w(s.width - render::legend_width), scale(plot_w / span), centre(at) {}
  int column(double x) const { return static_cast<int>(plot_w / 2 + (x - centre) * scale); }
};

TEST(Renderer, HeadlessContextHasARenderer) {
  render::Renderer r(256, 128);
  EXPECT_FALSE(r.gl_renderer().empty());
}

TEST(Renderer, PhasesAtKnownPixels) {
  const auto f = two_phase_frame();
  auto s = style(640, 240, 0.05);
  render::Renderer r(s.width, s.height);
  const auto img = r.draw(f, render::frame_view(f), s);
  // Plot area 640 - legend_width px wide for x in [-0.075, 3.075] (the view plus 2 dx), centred
  // in y: water centre (0.5, 0.5) and wall centre (2.5, 0.5) map to these pixels.
  const PlotAxis axis(s, 3.0 - 0.025 * 2 + 4 * 0.05, 1.5);
  const int py = 120;
  EXPECT_EQ(pixel(img, axis.column(0.5), py), (std::array<int, 3>{40, 110, 210}));  // water blue
  EXPECT_EQ(pixel(img, axis.column(2.5), py), (std::array<int, 3>{170, 170, 170})); // wall grey
  EXPECT_EQ(pixel(img, axis.column(1.5), py), (std::array<int, 3>{255, 255, 255})); // between

  // The phase legend is drawn and its longest name ("elastic soil") ends inside the image: the
  // last 8 columns stay white (with a 170 px band it ran 16 px past the right edge, cut).
  const std::array<int, 3> white{255, 255, 255};
  int past_edge = 0, legend = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = axis.plot_w; x < s.width; ++x)
      (x >= s.width - 8 ? past_edge : legend) += pixel(img, x, y) != white;
  EXPECT_EQ(past_edge, 0);
  EXPECT_GT(legend, 0);
}

TEST(Renderer, SameInputSameBytes) {
  const auto f = two_phase_frame();
  auto s = style(320, 160, 0.05);
  s.color = render::ColorBy::Velocity;
  const auto dir = fs::temp_directory_path() / "isph_render_test";
  fs::create_directories(dir);
  render::Renderer r(s.width, s.height);
  render::write_png(dir / "a.png", r.draw(f, render::frame_view(f), s));
  render::write_png(dir / "b.png", r.draw(f, render::frame_view(f), s));
  auto bytes = [](const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const auto a = bytes(dir / "a.png");
  EXPECT_GT(a.size(), 100u);
  EXPECT_EQ(a.substr(1, 3), "PNG");
  EXPECT_EQ(a, bytes(dir / "b.png"));
}

TEST(Renderer, BadRunDirectoryIsAnInputError) {
  const auto dir = fs::temp_directory_path() / "isph_render_bad";
  fs::remove_all(dir);
  render::RenderOptions o;
  o.run_dirs = {dir}; // missing
  o.out = dir / "out";
  EXPECT_EQ(render::render_run(o), 2);
  fs::create_directories(dir);
  std::ofstream(dir / "particles.h5") << "not hdf5 at all";
  EXPECT_EQ(render::render_run(o), 2);
  o.run_dirs = {fs::temp_directory_path()}; // a directory without particles.h5
  EXPECT_EQ(render::render_run(o), 2);
  o.run_dirs = {dir};
  o.color = "colour";
  EXPECT_EQ(render::render_run(o), 2);
  EXPECT_FALSE(fs::exists(dir / "out" / "frame_00000.png"));
}

/// A 2D frame: a structure of 10 x 4 particles (body 0, spacing 0.05, its lower left corner at
/// `corner`, turned by `angle` about it) and, below it, a water layer (body 1).
isph::FrameData structure_frame(std::array<double, 2> corner, double angle) {
  isph::FrameData f;
  const double dx = 0.05, c = std::cos(angle), s = std::sin(angle);
  std::uint32_t id = 0;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 4; ++j) {
      const double u = (i + 0.5) * dx, w = (j + 0.5) * dx;
      f.x.push_back({corner[0] + c * u - s * w, corner[1] + s * u + c * w, 0.0});
      f.phase.push_back(static_cast<int>(isph::Phase::Structure));
      f.body.push_back(0);
      f.id.push_back(id++);
    }
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 4; ++j) {
      f.x.push_back({(i + 0.5) * dx, (j + 0.5) * dx, 0.0});
      f.phase.push_back(static_cast<int>(isph::Phase::Water));
      f.body.push_back(1);
      f.id.push_back(id++);
    }
  f.v.assign(f.x.size(), {0, 0, 0});
  f.p.assign(f.x.size(), 0.0);
  return f;
}

TEST(Renderer, BodyPoseFitsAKnownRigidMotion) {
  // 2D: moved by (0.3, 0.1) and turned 0.4 rad about its corner.
  const auto a = structure_frame({0.5, 0.4}, 0.0), b = structure_frame({0.8, 0.5}, 0.4);
  const render::Pose p = render::body_pose(a, b, 0, true);
  for (std::size_t i = 0; i < 40; ++i) {
    const Eigen::Vector3d x0(a.x[i][0], a.x[i][1], 0), x1(b.x[i][0], b.x[i][1], 0);
    EXPECT_LT((p.R * x0 + p.t - x1).norm(), 1e-12);
  }
  EXPECT_NEAR(std::atan2(p.R(1, 0), p.R(0, 0)), 0.4, 1e-12);
  // 3D: a general rotation of a non-planar cloud.
  isph::FrameData c, d;
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  const Eigen::Vector3d t(0.1, -0.2, 0.3);
  for (std::uint32_t k = 0; k < 27; ++k) {
    const Eigen::Vector3d x(k % 3 * 0.1, k / 3 % 3 * 0.1, k / 9 * 0.1), y = R * x + t;
    c.x.push_back({x[0], x[1], x[2]});
    d.x.push_back({y[0], y[1], y[2]});
    c.id.push_back(k);
    d.id.push_back(26 - k);
    c.body.push_back(2);
    d.body.push_back(2);
  }
  std::reverse(d.x.begin(), d.x.end()); // ids matched, not slots
  const render::Pose q = render::body_pose(c, d, 2, false);
  EXPECT_LT((q.R - R).norm(), 1e-12);
  EXPECT_LT((q.t - t).norm(), 1e-12);
}

TEST(Renderer, StructureDrawnFromItsMeshAtItsPose) {
  const auto first = structure_frame({0.5, 0.4}, 0.0);
  const auto moved = structure_frame({1.2, 0.4}, 0.0); // moved right by 0.7 m
  render::RunDrawing d;
  d.first = first;
  d.dx = 0.05;
  d.meshes.push_back({0, geom::box_mesh({{0.5, 0.4, -0.1}, {1.0, 0.6, 0.1}})});
  auto s = style(640, 240, 0.05);
  render::Renderer r(s.width, s.height);
  render::View view = render::frame_view(first);
  render::apply_camera(view, "0,0:2,0.8");
  const auto img = d.draw(r, moved, view, s);
  // The view [0, 2] x [0, 0.8] plus 2 dx fills the plot area across (640 - legend_width px for
  // 2.2 m), centred.
  const PlotAxis axis(s, 2.2, 1.0);
  auto px = [&](double x) { return axis.column(x); };
  auto py = [&](double y) { return static_cast<int>(120 - (y - 0.4) * axis.scale); };
  const std::array<int, 3> red{170, 40, 40}, white{255, 255, 255};
  EXPECT_EQ(pixel(img, px(1.45), py(0.5)), red);   // the mesh where the body is now
  EXPECT_EQ(pixel(img, px(0.75), py(0.5)), white); // nothing where it was
  // The mesh is exact where the particles are not: its corner, which no disc covers fully.
  EXPECT_EQ(pixel(img, px(1.21), py(0.59)), red);
}

TEST(Renderer, ConcentrationAndStressColours) {
  isph::FrameData f;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j) {
        f.x.push_back({k * 1.0 + i * 0.05, j * 0.05, 0});
        f.phase.push_back(k == 2 ? 4 : 2 * k); // water, soil, elastic soil
      }
  const std::size_t n = f.x.size();
  f.v.assign(n, {0, 0, 0});
  f.p.assign(n, 0);
  f.concentration.assign(n, 0.0);
  f.stress.assign(n, {0, 0, 0, 0, 0, 0});
  for (std::size_t i = 100; i < n; ++i)
    f.concentration[i] = 1.0;
  // von Mises: uniaxial s gives |s|; pure shear t gives sqrt(3) t.
  f.stress[200] = {-3000, 0, 0, 0, 0, 0};
  f.stress[201] = {0, 0, 0, 1000, 0, 0};
  EXPECT_DOUBLE_EQ(render::field_value(f, 200, render::ColorBy::Stress), 3000.0);
  EXPECT_NEAR(render::field_value(f, 201, render::ColorBy::Stress), std::sqrt(3.0) * 1000, 1e-9);
  EXPECT_TRUE(render::coloured_by_field(4, render::ColorBy::Stress));
  EXPECT_FALSE(render::coloured_by_field(0, render::ColorBy::Stress));
  EXPECT_FALSE(render::coloured_by_field(1, render::ColorBy::Concentration));
  auto s = style(640, 200, 0.05);
  s.color = render::ColorBy::Concentration;
  render::Renderer r(s.width, s.height);
  const auto view = render::frame_view(f);
  const auto img = r.draw(f, view, s);
  const PlotAxis axis(s, view.hi[0] - view.lo[0] + 0.2, 0.5 * (view.lo[0] + view.hi[0]));
  auto px = [&](double x) { return axis.column(x); };
  EXPECT_EQ(pixel(img, px(0.2), 100), (std::array<int, 3>{68, 1, 84}));    // c = 0: viridis 0
  EXPECT_EQ(pixel(img, px(1.2), 100), (std::array<int, 3>{253, 231, 37})); // c = 1: viridis 1
  EXPECT_EQ(pixel(img, px(2.2), 100), (std::array<int, 3>{95, 120, 60}));  // elastic: its phase
  isph::FrameData old = f;
  old.concentration.clear();
  EXPECT_THROW(render::field_value(old, 0, render::ColorBy::Concentration), std::invalid_argument);
}

TEST(Renderer, ProfileLinesOverTheFrame) {
  // Water 0.2 m deep over soil 0.1 m deep on [0, 1]: the surface line at y = 0.3, the bed's at 0.1.
  isph::FrameData f;
  const double dx = 0.02;
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 15; ++j) {
      f.x.push_back({(i + 0.5) * dx, (j + 0.5) * dx, 0});
      f.phase.push_back(j < 5 ? 2 : 0);
    }
  f.v.assign(f.x.size(), {0, 0, 0});
  f.p.assign(f.x.size(), 0);
  render::RunDrawing d;
  d.first = f;
  d.dx = dx;
  d.profiles = true;
  auto s = style(640, 400, dx);
  render::Renderer r(s.width, s.height);
  render::View view = render::frame_view(f);
  render::apply_camera(view, "0,0:1,0.5");
  const auto img = d.draw(r, f, view, s);
  // The view plus 2 dx each side, 1.08 x 0.58 m, fills the plot area (640 - legend_width) x 400
  // px across.
  const PlotAxis axis(s, 1.0 + 4 * dx, 0.5);
  auto py = [&](double y) { return static_cast<int>(std::lround(200 - (y - 0.25) * axis.scale)); };
  const int x = axis.column(0.5);
  auto near_colour = [&](int y0, std::array<int, 3> c) {
    for (int y = y0 - 2; y <= y0 + 2; ++y)
      if (pixel(img, x, y) == c) return true;
    return false;
  };
  EXPECT_TRUE(near_colour(py(0.3), {235, 120, 20})); // free surface
  EXPECT_TRUE(near_colour(py(0.1), {0, 0, 0}));      // bed
}

TEST(Renderer, LongBoxFillsAWideImageIn3D) {
  // A flume 4 m long and 0.2 m wide and high, seen from the side: its corners fitted to the plot
  // area, it spans most of the width (a bounding sphere fitted to the height: 221 of 440 px).
  const double dx = 0.05;
  const auto f = lattice_block({80, 4, 4}, dx, [](int, int) { return 0; });
  auto s = style(640, 240, dx);
  render::Renderer r(s.width, s.height);
  render::View view = render::frame_view(f);
  ASSERT_TRUE(view.three_d);
  view.azimuth_deg = 0.0;
  view.elevation_deg = 0.0;
  const auto img = r.draw(f, view, s);
  const int plot_w = s.width - render::legend_width;
  int left = plot_w, right = -1;
  for (int y = 40; y < s.height; ++y) // below the time, top left
    for (int x = 0; x < plot_w; ++x)
      if (pixel(img, x, y) != std::array<int, 3>{255, 255, 255})
        left = std::min(left, x), right = std::max(right, x);
  EXPECT_GT(right - left, 0.8 * plot_w);
  EXPECT_GE(left, 0);
  EXPECT_LT(right, plot_w);
}

TEST(Renderer, CameraSpecifications) {
  render::View v;
  render::apply_camera(v, "1,2:3,4");
  EXPECT_EQ(v.lo[0], 1);
  EXPECT_EQ(v.hi[1], 4);
  v.three_d = true;
  render::apply_camera(v, "10,40,2");
  EXPECT_EQ(v.azimuth_deg, 10);
  EXPECT_EQ(v.elevation_deg, 40);
  EXPECT_EQ(v.zoom, 2);
  for (const char* bad : {"1,2:3", "a,b", "3,1:1,3", "1", "10,40,-1", "1,2:3,4"})
    EXPECT_THROW(render::apply_camera(v, bad), std::invalid_argument) << bad; // 3D wants z
}

TEST(Renderer, StackedImagesKeepEachImage) {
  render::Image a, b;
  a.width = 100, a.height = 50, b.width = 80, b.height = 30;
  a.rgb.assign(100 * 50 * 3, 10);
  b.rgb.assign(80 * 30 * 3, 200);
  const auto all = render::stack_images({a, b}, {"", ""});
  EXPECT_EQ(all.width, 100);
  EXPECT_EQ(all.height, 80);
  EXPECT_EQ(pixel(all, 50, 10), (std::array<int, 3>{10, 10, 10}));
  EXPECT_EQ(pixel(all, 40, 60), (std::array<int, 3>{200, 200, 200}));
  EXPECT_EQ(pixel(all, 90, 60), (std::array<int, 3>{255, 255, 255}));
}

} // namespace

TEST(CsvTable, WhatATestsResultHoldsComesFromTheAboutFileBesideIt) {
  // A validation result of the tests: the CSV begins with its header, FILE.about says what it is.
  const auto file = std::filesystem::temp_directory_path() / "isph_csv_table_test.csv";
  std::ofstream(file) << "time,front_x\n0,1.5\n0.1,2\n";
  render::Table bare;
  ASSERT_TRUE(render::read_table(file, bare));
  EXPECT_EQ(bare.comment, "");
  std::ofstream(file.string() + ".about") << "front: right edge of the last bin\n";
  render::Table t;
  ASSERT_TRUE(render::read_table(file, t));
  EXPECT_EQ(t.comment, "front: right edge of the last bin");
  EXPECT_EQ(t.names, (std::vector<std::string>{"time", "front_x"}));
  EXPECT_EQ(t.numbers("front_x"), (std::vector<double>{1.5, 2.0}));
  std::filesystem::remove(file);
  std::filesystem::remove(file.string() + ".about");
}

TEST(CsvTable, UnitsComeFromTheRunsRunJson) {
  const auto dir = std::filesystem::temp_directory_path() / "isph_csv_units_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "run.json")
      << "{\n  \"isph_version\": \"0.1.0\",\n  \"csv\": {\n    \"probes.csv\": {\"about\": \"a\", "
         "\"units\": {\"time\": \"s\", \"p1\": \"Pa\", \"n\": \"\"}}\n  }\n}\n";
  render::Table t;
  EXPECT_TRUE(render::read_units(dir, "probes.csv", t));
  EXPECT_EQ(t.unit("p1"), "Pa");
  EXPECT_EQ(t.unit("time"), "s");
  EXPECT_EQ(t.unit("n"), "");
  EXPECT_EQ(t.unit("missing"), "");
  EXPECT_FALSE(render::read_units(dir, "metrics.csv", t)); // not described
  EXPECT_TRUE(t.units.empty());
  std::filesystem::remove(dir / "run.json");
  EXPECT_FALSE(render::read_units(dir, "probes.csv", t)); // no run.json
  std::filesystem::remove_all(dir);
}

TEST(Renderer, WaterSurfaceIn3DIsDrawnAndDeterministic) {
  // A 3D block of water (spacing 0.05) on a soil layer: drawn as surfaces, the centre of the
  // image is lit water blue, and drawing it again gives the same pixels; as spheres too.
  const double dx = 0.05;
  auto f = lattice_block({20, 10, 8}, dx, [](int, int k) {
    return static_cast<int>(k < 2 ? isph::Phase::Soil : isph::Phase::Water);
  });
  for (std::size_t n = 0; n < f.x.size(); ++n)
    f.v[n][0] = 2.0 * f.x[n][0];
  auto s = style(480, 320, dx);
  render::Renderer r(s.width, s.height);
  const auto view = render::frame_view(f);
  const auto surface = r.draw(f, view, s);
  EXPECT_EQ(surface.rgb, r.draw(f, view, s).rgb);
  const auto centre = pixel(surface, (s.width - render::legend_width) / 2, s.height / 2);
  EXPECT_GT(centre[2], centre[0] + 60) << "not water blue";
  EXPECT_GT(centre[2], centre[1] + 20) << "not water blue";
  s.surfaces = false;
  const auto spheres = r.draw(f, view, s);
  EXPECT_NE(spheres.rgb, surface.rgb);
  s.color = render::ColorBy::Velocity;
  s.value_max = 2.0;
  s.surfaces = true;
  const auto by_speed = r.draw(f, view, s);
  EXPECT_EQ(by_speed.rgb, r.draw(f, view, s).rgb);
  EXPECT_NE(by_speed.rgb, surface.rgb);
}

TEST(ProfileLine, NeverBridgesAGapOfMoreThanAFewSpacings) {
  // Bins of 2 dx: a surface sloping by dx a bin, a spray drop 10 dx above it, the surface again,
  // an empty bin, a crest 6 dx above the water behind it (the air under a plunging jet), then a
  // film on a dry floor 8 dx below the crest's neighbour.
  const double dx = 0.01;
  isph::HeightProfile h;
  h.x_lo = 0.0;
  h.bin = 2 * dx;
  const double nan = NAN;
  h.surface = {0.10, 0.11, 0.12, 0.22, 0.12, 0.11, nan, 0.10, 0.10, 0.16, 0.16, 0.08, 0.08};
  const auto pieces = render::profile_line(h, h.surface, 3 * dx);
  ASSERT_EQ(pieces.size(), 5u); // the drop, a piece of one point, draws nothing
  const std::vector<std::size_t> sizes{3, 2, 2, 2, 2};
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    EXPECT_EQ(pieces[k].size(), sizes[k]) << "piece " << k;
    for (std::size_t i = 1; i < pieces[k].size(); ++i)
      EXPECT_LE(
          std::hypot(pieces[k][i][0] - pieces[k][i - 1][0], pieces[k][i][1] - pieces[k][i - 1][1]),
          3 * dx);
  }
  EXPECT_DOUBLE_EQ(pieces[0][0][0], h.x(0));
  EXPECT_DOUBLE_EQ(pieces[1][0][1], 0.12); // after the drop
  EXPECT_DOUBLE_EQ(pieces[3][0][1], 0.16); // the crest, apart from the water behind it
  // Without a bound on the gap: one line through every bin but the empty one.
  const auto joined = render::profile_line(h, h.surface, INFINITY);
  ASSERT_EQ(joined.size(), 2u);
  EXPECT_EQ(joined[0].size() + joined[1].size(), 12u);
}
