/// \file mesh_fuzz.cpp
/// libFuzzer target: any bytes read as an STL, OBJ or PLY file (the first byte picks which) either
/// load and get checked (geom::check_mesh, as `isph mesh check` does) or are refused with a
/// MeshError; anything else is a finding. Seeds: the meshes in assets/.
#include "geom/mesh.hpp"
#include "geom/mesh_check.hpp"
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const ext[3] = {".stl", ".obj", ".ply"};
  const auto file = std::filesystem::temp_directory_path() /
                    ("isph_mesh_fuzz_" + std::to_string(getpid()) + ext[data[0] % 3]);
  std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(data + 1), size - 1);
  try {
    geom::TriangleMesh m = geom::load_mesh(file);
    geom::check_mesh(m, file.string());
  } catch (const geom::MeshError&) {
  }
  std::filesystem::remove(file);
  return 0;
}
