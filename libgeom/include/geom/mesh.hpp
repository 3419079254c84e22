#pragma once
/// \file mesh.hpp
/// Triangle meshes: import (assimp: STL ASCII/binary, OBJ; CGAL: PLY) and placement in a scene.
#include "geom/lattice.hpp"
#include <filesystem>
#include <stdexcept>
#include <string>

namespace geom {

/// A fault of a mesh file or of a mesh, with the file and what is wrong in the message.
struct MeshError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// An indexed triangle mesh, coordinates in metres once placed.
struct TriangleMesh {
  std::vector<Point> vertices;
  std::vector<std::array<std::uint32_t, 3>> faces;
};

/// Reads every triangle of a mesh file (STL and OBJ with assimp: all meshes of the file, node
/// transforms applied, identical vertices joined; PLY with CGAL). Throws MeshError naming the file
/// when it is missing, empty, unreadable or holds no triangle.
TriangleMesh load_mesh(const std::filesystem::path& file);

/// Writes `m` as a Wavefront OBJ file (vertices in metres, one face per triangle), `comment` as
/// its first line, through a temporary file renamed into place. Throws MeshError naming the file
/// when it cannot be written.
void write_obj(const std::filesystem::path& file, const TriangleMesh& m,
               const std::string& comment);

/// Placement of a mesh: x' = R (scale x) + translate, R = Rz(c) Ry(b) Rx(a) for rotate = [a, b, c]
/// degrees about the origin of the file's coordinates.
struct Transform {
  double scale = 1.0;
  Point rotate_deg{0, 0, 0};
  Point translate{0, 0, 0};
};

/// The scale factor of a length unit: m, cm, mm (and in, ft); throws MeshError otherwise.
double unit_scale(const std::string& unit);

/// The mesh with every vertex transformed.
TriangleMesh transformed(const TriangleMesh& m, const Transform& t);

/// The closed, outward-oriented mesh of a box (12 triangles).
TriangleMesh box_mesh(const Box& b);

/// The bounding box of the vertices.
Box bounding_box(const TriangleMesh& m);

} // namespace geom
