#include "geom/mesh.hpp"
#include "mesh_ply.hpp"
#include <algorithm>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <numbers>

namespace geom {

namespace {

void collect(const aiScene* s, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh& out) {
  const aiMatrix4x4 m = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* mesh = s->mMeshes[node->mMeshes[k]];
    const auto base = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = m * mesh->mVertices[v];
      out.vertices.push_back({p.x, p.y, p.z});
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue; // points and lines of a file are not surface
      out.faces.push_back(
          {base + face.mIndices[0], base + face.mIndices[1], base + face.mIndices[2]});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect(s, node->mChildren[c], m, out);
}

/// A binary STL is an 80-byte header, a triangle count n and 50 bytes per triangle: a file whose
/// size does not match its count is cut short or not an STL file at all (assimp would only say
/// that it cannot tell the format). ASCII STL files start with "solid" and are left to assimp.
void check_stl_size(const std::filesystem::path& file, std::uintmax_t size) {
  std::ifstream in(file, std::ios::binary);
  char head[84] = {};
  in.read(head, sizeof head);
  const auto got = static_cast<std::size_t>(in.gcount());
  if (got >= 5 && std::string(head, 5) == "solid") return;
  const std::string name = file.string();
  if (got < 84)
    throw MeshError(fmt::format("{}: {} bytes, too short for a binary STL (its header alone is 84 "
                                "bytes) and not an ASCII STL (no 'solid' at the start)",
                                name, size));
  std::uint32_t n = 0;
  std::memcpy(&n, head + 80, 4);
  const std::uintmax_t expected = 84 + 50 * std::uintmax_t{n};
  if (expected == size) return;
  if (expected > size && expected < 100 * size)
    throw MeshError(fmt::format("{}: truncated binary STL: its header announces {} triangles "
                                "({} bytes) but the file holds {} bytes; export it again",
                                name, n, expected, size));
  throw MeshError(fmt::format("{}: not an STL file: no 'solid' at the start of an ASCII STL, and "
                              "the triangle count of a binary one ({}) does not match the size "
                              "({} bytes)",
                              name, n, size));
}

} // namespace

TriangleMesh load_mesh(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw MeshError(name + ": no such file");
  const auto size = std::filesystem::file_size(file, ec);
  if (size == 0) throw MeshError(name + ": the file is empty");
  auto ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".stl") check_stl_size(file, size);
  TriangleMesh out;
  if (ext == ".ply") {
    out = read_ply(file);
    if (out.faces.empty()) throw MeshError(name + ": holds no triangle");
    return out;
  }
  Assimp::Importer importer;
  // DropNormals: STL stores a normal per facet, which otherwise keeps facet vertices apart and
  // leaves the mesh open (shared toolchain notes).
  const aiScene* s = importer.ReadFile(
      name, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_DropNormals);
  if (!s || !s->mRootNode)
    throw MeshError(name + ": cannot be read as a mesh (" + importer.GetErrorString() + ")");
  collect(s, s->mRootNode, aiMatrix4x4(), out);
  if (out.faces.empty()) throw MeshError(name + ": holds no triangle");
  return out;
}

double unit_scale(const std::string& unit) {
  if (unit == "m") return 1.0;
  if (unit == "cm") return 0.01;
  if (unit == "mm") return 0.001;
  if (unit == "in") return 0.0254;
  if (unit == "ft") return 0.3048;
  throw MeshError("unit '" + unit + "' is not one of: m, cm, mm, in, ft");
}

TriangleMesh transformed(const TriangleMesh& m, const Transform& t) {
  const double d = std::numbers::pi / 180.0;
  const double ca = std::cos(t.rotate_deg[0] * d), sa = std::sin(t.rotate_deg[0] * d);
  const double cb = std::cos(t.rotate_deg[1] * d), sb = std::sin(t.rotate_deg[1] * d);
  const double cc = std::cos(t.rotate_deg[2] * d), sc = std::sin(t.rotate_deg[2] * d);
  // R = Rz Ry Rx
  const double R[3][3] = {{cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa},
                          {sc * cb, sc * sb * sa + cc * ca, sc * sb * ca - cc * sa},
                          {-sb, cb * sa, cb * ca}};
  TriangleMesh out = m;
  for (auto& v : out.vertices) {
    const Point s{v[0] * t.scale, v[1] * t.scale, v[2] * t.scale};
    for (int a = 0; a < 3; ++a)
      v[a] = R[a][0] * s[0] + R[a][1] * s[1] + R[a][2] * s[2] + t.translate[a];
  }
  return out;
}

TriangleMesh box_mesh(const Box& b) {
  TriangleMesh m;
  for (int k = 0; k < 8; ++k)
    m.vertices.push_back(
        {(k & 1) ? b.hi[0] : b.lo[0], (k & 2) ? b.hi[1] : b.lo[1], (k & 4) ? b.hi[2] : b.lo[2]});
  // Two triangles per side, counter-clockwise seen from outside.
  m.faces = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

Box bounding_box(const TriangleMesh& m) {
  Box b{{INFINITY, INFINITY, INFINITY}, {-INFINITY, -INFINITY, -INFINITY}};
  for (const auto& v : m.vertices)
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = std::min(b.lo[a], v[a]);
      b.hi[a] = std::max(b.hi[a], v[a]);
    }
  return b;
}

void write_obj(const std::filesystem::path& file, const TriangleMesh& m,
               const std::string& comment) {
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << "# " << comment << "\n";
    for (const auto& v : m.vertices)
      out << fmt::format("v {:.17g} {:.17g} {:.17g}\n", v[0], v[1], v[2]);
    for (const auto& f : m.faces)
      out << fmt::format("f {} {} {}\n", f[0] + 1, f[1] + 1, f[2] + 1);
    if (!out) throw MeshError(fmt::format("{}: cannot be written", file.string()));
  }
  std::filesystem::rename(tmp, file);
}

} // namespace geom
