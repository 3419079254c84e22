// PLY files are read with CGAL rather than assimp: assimp 5.2's PLY reader hangs on a header cut
// short and crashes on a binary body that does not match its header.
#include "mesh_ply.hpp"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/PLY.h>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace geom {

namespace {

/// Checks the header's structure that CGAL 5.5's reader takes for granted (both found by fuzzing,
/// tests/fuzz): a `property` line before any `element` line makes it index an empty list, and a
/// vertex coordinate of an integer type makes it call through a null pointer. Leaves `in` where
/// it was.
void check_ply_header(std::istream& in, const std::string& name) {
  const auto start = in.tellg();
  std::string line, element;
  for (int n = 1; std::getline(in, line) && n <= 10000; ++n) {
    std::istringstream words(line); // the words, as CGAL reads them
    std::string word, type, property;
    words >> word;
    if (word == "end_header") break;
    if (word == "element") words >> element;
    if (word != "property") continue;
    if (element.empty())
      throw MeshError(fmt::format("{}:{}: a PLY 'property' before any 'element' line", name, n));
    words >> type >> property;
    const bool coordinate = property == "x" || property == "y" || property == "z";
    const bool real = type == "float" || type == "float32" || type == "double" || type == "float64";
    if (element == "vertex" && coordinate && !real)
      throw MeshError(fmt::format("{}:{}: the vertex coordinate '{}' is of type '{}'; PLY "
                                  "coordinates must be float or double",
                                  name, n, property, type));
  }
  in.clear();
  in.seekg(start);
}

} // namespace

TriangleMesh read_ply(const std::filesystem::path& file) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  check_ply_header(in, name);
  std::vector<K::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_PLY(in, points, polygons, CGAL::parameters::verbose(false)))
    throw MeshError(name + ": cannot be read as a PLY mesh (a header without 'end_header', a "
                           "body shorter than its header announces, or not a PLY file)");
  TriangleMesh out;
  for (const auto& p : points)
    out.vertices.push_back({p.x(), p.y(), p.z()});
  for (const auto& poly : polygons) {
    for (const auto v : poly)
      if (v >= points.size())
        throw MeshError(name + ": a face refers to vertex " + std::to_string(v) + " of " +
                        std::to_string(points.size()));
    // Polygons with more than three corners as triangle fans (PLY faces are convex in practice).
    for (std::size_t k = 1; k + 1 < poly.size(); ++k)
      out.faces.push_back({static_cast<std::uint32_t>(poly[0]), static_cast<std::uint32_t>(poly[k]),
                           static_cast<std::uint32_t>(poly[k + 1])});
  }
  return out;
}

} // namespace geom
