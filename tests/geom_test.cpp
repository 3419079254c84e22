/// \file geom_test.cpp
/// libgeom: mesh import and its faults, checks and repairs, seeding from meshes, mass properties.
#include "geom/extruded_profile.hpp"
#include "geom/mass_properties.hpp"
#include "geom/mesh_check.hpp"
#include "geom/mesh_seed.hpp"
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

namespace {

namespace fs = std::filesystem;
using geom::Point;

const fs::path assets = fs::path(ISPH_SOURCE_DIR) / "assets" / "meshes";

/// A scratch directory for the bad files of one test.
fs::path scratch(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("isph_geom_test_" + name);
  fs::create_directories(d);
  return d;
}

void write_text(const fs::path& f, const std::string& s) {
  std::ofstream(f, std::ios::binary) << s;
}

/// A UV sphere of radius r: `rings` latitude bands, 2 rings longitudes, outward.
geom::TriangleMesh sphere(double r, int rings) {
  geom::TriangleMesh m;
  const int seg = 2 * rings;
  const double pi = std::numbers::pi;
  m.vertices.push_back({0, 0, r});
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < seg; ++j) {
      const double t = pi * i / rings, p = 2 * pi * j / seg;
      m.vertices.push_back(
          {r * std::sin(t) * std::cos(p), r * std::sin(t) * std::sin(p), r * std::cos(t)});
    }
  m.vertices.push_back({0, 0, -r});
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * seg + j % seg); };
  const auto south = static_cast<std::uint32_t>(m.vertices.size() - 1);
  for (int j = 0; j < seg; ++j) {
    m.faces.push_back({0, at(1, j), at(1, j + 1)});
    for (int i = 1; i + 1 < rings; ++i) {
      m.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
    m.faces.push_back({at(rings - 1, j), south, at(rings - 1, j + 1)});
  }
  return m;
}

TEST(Geom, UnitCubeGivesExactly1000Particles) {
  const auto cube = geom::box_mesh({{0, 0, 0}, {1, 1, 1}});
  EXPECT_EQ(geom::mesh_nodes(cube, 0.1, 3).size(), 1000u);
  EXPECT_EQ(geom::mesh_nodes(cube, 0.1, 2, 0.5).size(), 100u); // its section z = 0.5
  // The same cube from a file, shifted off the lattice by a quarter spacing: still 1000.
  geom::TriangleMesh shifted = cube;
  for (auto& v : shifted.vertices)
    for (auto& c : v)
      c += 0.025;
  EXPECT_EQ(geom::mesh_nodes(shifted, 0.1, 3).size(), 1000u);
}

TEST(Geom, SphereParticleVolumeWithinOnePercent) {
  const double r = 0.5, dx = 2 * r / 40; // 40 particles per diameter
  const auto s = sphere(r, 96);
  const double exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double seeded = geom::mesh_nodes(s, dx, 3).size() * dx * dx * dx;
  EXPECT_LT(std::abs(seeded / exact - 1), 0.01) << seeded << " vs " << exact;
  // 2D: the equator's disc.
  const double disc = geom::mesh_nodes(s, dx, 2, 0.0).size() * dx * dx;
  EXPECT_LT(std::abs(disc / (std::numbers::pi * r * r) - 1), 0.01);
}

TEST(Geom, ShellKeepsOnlyTheLayersOnTheSolidSide) {
  // A 1 m cube, shell of 3 layers at dx = 0.1: the cube minus its 0.4 m core.
  const auto cube = geom::box_mesh({{0, 0, 0}, {1, 1, 1}});
  const auto shell = geom::mesh_nodes(cube, 0.1, 3, 0.0, 0.3);
  EXPECT_EQ(shell.size(), 1000u - 64u);
  for (const auto& p : shell)
    for (double c : p)
      EXPECT_TRUE(c > 0 && c < 1);
}

/// Exact inertia of an a x b x c box of mass m about its centre, in its own axes.
std::array<double, 3> box_inertia(double m, double a, double b, double c) {
  return {m * (b * b + c * c) / 12, m * (a * a + c * c) / 12, m * (a * a + b * b) / 12};
}

TEST(Geom, MassPropertiesOfABoxAreExact) {
  const double rho = 2800, a = 0.3, b = 0.2, c = 0.1;
  const geom::Box box{{1, 2, 3}, {1 + a, 2 + b, 3 + c}};
  const auto mp = geom::mesh_mass_properties(geom::box_mesh(box), rho);
  const double m = rho * a * b * c;
  EXPECT_NEAR(mp.volume, a * b * c, 1e-15);
  EXPECT_NEAR(mp.mass, m, 1e-12);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(mp.centre[k], (box.lo[k] + box.hi[k]) / 2, 1e-12);
  const auto I = box_inertia(m, a, b, c);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(mp.inertia[3 * i + j], i == j ? I[i] : 0.0, 1e-12);
  // Its particles (whole cells of the lattice) give the same values, cell inertia included.
  const double dx = 0.01;
  const auto x = geom::mesh_nodes(geom::box_mesh(box), dx, 3);
  const auto pp = geom::particle_mass_properties(x, dx, 3, rho);
  EXPECT_NEAR(pp.mass, m, 1e-9 * m);
  for (int k = 0; k < 9; ++k)
    EXPECT_NEAR(pp.inertia[k], mp.inertia[k], 1e-9 * I[0]);
  // 2D: its section, per metre of depth.
  const auto sp = geom::section_mass_properties(
      geom::MeshSection(geom::box_mesh(box), 3 + c / 2).polygons(), rho);
  EXPECT_NEAR(sp.volume, a * b, 1e-12);
  EXPECT_NEAR(sp.inertia[8], rho * a * b * (a * a + b * b) / 12, 1e-9);
}

TEST(Geom, MassPropertiesOfARotatedBoxAreExact) {
  const double rho = 1000, a = 0.4, b = 0.2, c = 0.1;
  geom::Transform t;
  t.rotate_deg = {30, 45, 60};
  t.translate = {0.5, -0.2, 1.0};
  const auto m =
      geom::transformed(geom::box_mesh({{-a / 2, -b / 2, -c / 2}, {a / 2, b / 2, c / 2}}), t);
  const auto mp = geom::mesh_mass_properties(m, rho);
  const double mass = rho * a * b * c;
  EXPECT_NEAR(mp.mass, mass, 1e-12);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(mp.centre[k], t.translate[k], 1e-12);
  // Exact: R diag(I) R^T, R = Rz Ry Rx (the columns of R are the images of the box's axes).
  const auto I = box_inertia(mass, a, b, c);
  geom::Transform rot;
  rot.rotate_deg = t.rotate_deg;
  const auto axes =
      geom::transformed(geom::TriangleMesh{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {}}, rot);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double e = 0;
      for (int k = 0; k < 3; ++k)
        e += axes.vertices[k][i] * I[k] * axes.vertices[k][j];
      EXPECT_NEAR(mp.inertia[3 * i + j], e, 1e-12) << i << j;
    }
  // Its particles agree within the lattice error (dx = b / 20).
  const double dx = 0.01;
  const auto pp = geom::particle_mass_properties(geom::mesh_nodes(m, dx, 3), dx, 3, rho);
  EXPECT_NEAR(pp.mass / mass, 1.0, 0.03);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(pp.centre[k], mp.centre[k], dx / 2);
  for (int k = 0; k < 9; ++k)
    EXPECT_NEAR(pp.inertia[k], mp.inertia[k], 0.05 * I[0]);
}

TEST(Geom, AssetsLoadClosedAndClean) {
  for (const auto* name : {"flume.stl", "seawall.stl", "seawall_ascii.stl", "seawall.obj",
                           "wedge.stl", "wedge.ply", "extended_structure.stl", "soil_hump.stl"}) {
    auto m = geom::load_mesh(assets / name);
    const auto r = geom::check_mesh(m, name);
    EXPECT_TRUE(r.ok()) << name;
    EXPECT_TRUE(r.warnings.empty()) << name;
    EXPECT_GT(r.volume, 0) << name;
  }
  // ASCII STL, binary STL and OBJ of the seawall are the same solid.
  auto a = geom::load_mesh(assets / "seawall.stl"), b = geom::load_mesh(assets / "seawall.obj");
  EXPECT_NEAR(geom::check_mesh(a, "a").volume, geom::check_mesh(b, "b").volume, 1e-9);
}

TEST(Geom, UnitsScaleTheMesh) {
  EXPECT_DOUBLE_EQ(geom::unit_scale("mm"), 0.001);
  EXPECT_THROW(geom::unit_scale("furlong"), geom::MeshError);
  geom::Transform t;
  t.scale = 1000 * geom::unit_scale("mm");
  const auto m = geom::transformed(geom::box_mesh({{0, 0, 0}, {1, 1, 1}}), t);
  EXPECT_DOUBLE_EQ(geom::bounding_box(m).hi[0], 1.0);
}

/// The message of the MeshError that loading `f` throws ("" if none).
std::string load_error(const fs::path& f) {
  try {
    geom::load_mesh(f);
  } catch (const geom::MeshError& e) {
    return e.what();
  }
  return "";
}

TEST(Geom, BadFilesGiveTheirOwnMessage) {
  const auto d = scratch("bad_files");
  EXPECT_NE(load_error(d / "missing.stl").find("no such file"), std::string::npos);
  write_text(d / "empty.stl", "");
  EXPECT_NE(load_error(d / "empty.stl").find("the file is empty"), std::string::npos);
  std::mt19937 gen(7);
  std::string noise(4096, '\0');
  for (auto& ch : noise)
    ch = static_cast<char>(gen() & 0xFF);
  write_text(d / "random.stl", noise);
  EXPECT_NE(load_error(d / "random.stl").find("not an STL file"), std::string::npos);
  write_text(d / "random.obj", noise);
  EXPECT_NE(load_error(d / "random.obj"), "");
  std::ifstream in(assets / "seawall.stl", std::ios::binary);
  std::string stl((std::istreambuf_iterator<char>(in)), {});
  write_text(d / "truncated.stl", stl.substr(0, stl.size() - 70));
  const auto truncated = load_error(d / "truncated.stl");
  EXPECT_NE(truncated.find("truncated binary STL"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("12 triangles"), std::string::npos) << truncated;
  write_text(d / "cut_ascii.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                                  "   vertex 1 0");
  EXPECT_NE(load_error(d / "cut_ascii.stl").find("cannot be read as a mesh"), std::string::npos);
  // PLY: a header cut short (assimp hangs on it), a binary body that does not match the header
  // (assimp crashes on it), an index out of range.
  write_text(d / "cut_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\n");
  EXPECT_NE(load_error(d / "cut_header.ply").find("cannot be read as a PLY mesh"),
            std::string::npos);
  std::ifstream ply_in(assets / "wedge.ply");
  std::string ply((std::istreambuf_iterator<char>(ply_in)), {});
  const auto binary = ply.replace(ply.find("ascii"), 5, "binary_little_endian");
  write_text(d / "bad_binary.ply", binary);
  EXPECT_NE(load_error(d / "bad_binary.ply").find("cannot be read as a PLY mesh"),
            std::string::npos);
  write_text(d / "bad_index.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                  "property float y\nproperty float z\nelement face 1\n"
                                  "property list uchar int vertex_indices\nend_header\n"
                                  "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  EXPECT_NE(load_error(d / "bad_index.ply"), "");
  // Found by fuzzing (tests/fuzz/mesh_fuzz.cpp): a property before any element made CGAL's
  // reader index an empty list (undefined behaviour).
  write_text(d / "orphan_property.ply", "ply\nformat ascii 1.0\nproperty float y\n"
                                        "element face 1\nproperty list uchar int vertex_indices\n"
                                        "end_header\n3 0 1 2\n");
  EXPECT_NE(load_error(d / "orphan_property.ply").find("orphan_property.ply:3: a PLY 'property'"),
            std::string::npos)
      << load_error(d / "orphan_property.ply");
  // Also found by fuzzing: an integer vertex coordinate made CGAL's reader call through a null
  // pointer.
  write_text(d / "int_coordinate.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"
                                       "property float x\nproperty float y\nproperty int32 z\n"
                                       "element face 1\nproperty list uchar int vertex_indices\n"
                                       "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(load_error(d / "int_coordinate.ply")
                .find("int_coordinate.ply:6: the vertex coordinate 'z' is of type 'int32'"),
            std::string::npos)
      << load_error(d / "int_coordinate.ply");
  write_text(d / "points.obj", "v 0 0 0\nv 1 0 0\n");
  EXPECT_NE(load_error(d / "points.obj"), "");
}

TEST(Geom, FaultyMeshesAreReportedWithCounts) {
  auto open = geom::box_mesh({{0, 0, 0}, {1, 1, 1}});
  open.faces.pop_back();
  const auto r_open = geom::check_mesh(open, "open.obj");
  EXPECT_FALSE(r_open.ok());
  EXPECT_EQ(r_open.border_edges, 3u);
  EXPECT_NE(r_open.faults[0].find("not closed (3 border edges)"), std::string::npos);

  // Two top corners swapped: the surface passes through itself.
  auto twisted = geom::box_mesh({{0, 0, 0}, {1, 1, 1}});
  std::swap(twisted.vertices[4], twisted.vertices[7]);
  const auto r_twisted = geom::check_mesh(twisted, "twisted.obj");
  EXPECT_FALSE(r_twisted.ok());
  EXPECT_GT(r_twisted.self_intersections, 0u);

  // Inverted normals: repaired with a warning, the volume comes out positive.
  auto inverted = geom::box_mesh({{0, 0, 0}, {2, 1, 1}});
  for (auto& f : inverted.faces)
    std::swap(f[1], f[2]);
  const auto r_inv = geom::check_mesh(inverted, "inverted.obj");
  EXPECT_TRUE(r_inv.ok());
  EXPECT_TRUE(r_inv.inverted);
  EXPECT_NEAR(r_inv.volume, 2.0, 1e-12);
  EXPECT_NEAR(geom::mesh_mass_properties(inverted, 1.0).volume, 2.0, 1e-12);

  // One face flipped: the orientation is made consistent.
  auto flipped = geom::box_mesh({{0, 0, 0}, {1, 1, 1}});
  std::swap(flipped.faces[3][1], flipped.faces[3][2]);
  const auto r_flip = geom::check_mesh(flipped, "flipped.obj");
  EXPECT_TRUE(r_flip.ok());
  EXPECT_GT(r_flip.misoriented_faces, 0u);
  EXPECT_NEAR(r_flip.volume, 1.0, 1e-12);

  // A degenerate face is removed.
  auto degenerate = geom::box_mesh({{0, 0, 0}, {1, 1, 1}});
  degenerate.faces.push_back({0, 0, 1});
  const auto r_deg = geom::check_mesh(degenerate, "degenerate.obj");
  EXPECT_TRUE(r_deg.ok());
  EXPECT_EQ(r_deg.degenerate_faces, 1u);
  EXPECT_EQ(r_deg.faces, 12u);

  // A flat (zero-volume) closed surface: two triangles back to back.
  geom::TriangleMesh flat{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 1}}};
  EXPECT_FALSE(geom::check_mesh(flat, "flat.obj").ok());
}

TEST(Geom, ExtrudedProfileIsAClosedSolidOfTheProfilesArea) {
  // A composite beach (flat, steep, gentle: one concave and one convex corner), x along, z up,
  // extruded over y in [-0.5, 1.5]: the area under it above the base, trapezium by trapezium.
  const std::vector<geom::ProfilePoint> bed{{0.0, 0.1}, {1.0, 0.1}, {1.5, 0.63}, {3.0, 0.7}};
  const double base = -0.2;
  auto m = geom::extruded_profile(bed, base, 0, 2, -0.5, 1.5);
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < bed.size(); ++i)
    area += (bed[i + 1][0] - bed[i][0]) * (0.5 * (bed[i][1] + bed[i + 1][1]) - base);
  const auto r = geom::check_mesh(m, "bed");
  EXPECT_TRUE(r.ok());
  EXPECT_FALSE(r.inverted);
  EXPECT_EQ(r.misoriented_faces, 0u);
  EXPECT_EQ(r.border_edges, 0u);
  EXPECT_NEAR(r.volume, 2.0 * area, 1e-12);
  const auto box = geom::bounding_box(m);
  EXPECT_EQ(box.lo[1], -0.5);
  EXPECT_EQ(box.hi[2], 0.7);

  // In 2D (x along, y up, extruded over z) its section seeds the lattice nodes under the line.
  const double dx = 0.05;
  const auto m2 = geom::extruded_profile(bed, base, 0, 1, -1.0, 1.0);
  const auto nodes = geom::mesh_nodes(m2, dx, 2);
  std::size_t under = 0;
  for (long i = 0; (i + 0.5) * dx < 3.0; ++i)
    for (long j = -10; j < 20; ++j) {
      const double x = (i + 0.5) * dx, y = (j + 0.5) * dx;
      std::size_t k = 0;
      while (bed[k + 1][0] < x)
        ++k;
      const double t = (x - bed[k][0]) / (bed[k + 1][0] - bed[k][0]);
      under += y > base && y < bed[k][1] + t * (bed[k + 1][1] - bed[k][1]);
    }
  EXPECT_EQ(nodes.size(), under);

  EXPECT_THROW(geom::extruded_profile({{0, 1}}, 0, 0, 1, -1, 1), geom::MeshError);
  EXPECT_THROW(geom::extruded_profile({{0, 1}, {0, 2}}, 0, 0, 1, -1, 1), geom::MeshError);
  EXPECT_THROW(geom::extruded_profile({{0, 1}, {1, -1}}, 0, 0, 1, -1, 1), geom::MeshError);
  EXPECT_THROW(geom::extruded_profile(bed, base, 1, 1, -1, 1), geom::MeshError);
  EXPECT_THROW(geom::extruded_profile(bed, base, 0, 1, 1, 1), geom::MeshError);
}

} // namespace
