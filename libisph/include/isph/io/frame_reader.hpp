#pragma once
/// \file frame_reader.hpp
/// Reads back the frames FrameWriter wrote (DIR/particles.h5), for rendering and post-processing.
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace isph {

/// One output frame: per-particle position and velocity (z = 0 in 2D), pressure, phase,
/// permanent id and scene body; the soil concentration and the stress where the file has them
/// (empty otherwise: files of earlier versions).
struct FrameData {
  double time = 0.0;
  std::vector<std::array<double, 3>> x, v;
  std::vector<double> p;
  std::vector<int> phase;
  std::vector<std::uint32_t> id;
  std::vector<std::uint16_t> body;
  std::vector<double> concentration;         ///< soil volume fraction c (Eq. 22)
  std::vector<std::array<double, 6>> stress; ///< xx, yy, zz, xy, yz, xz [Pa]
};

/// The times of the frames in `file`, in frame order. Throws std::runtime_error naming the file
/// when it is missing, is not HDF5, or holds no frame.
std::vector<double> frame_times(const std::filesystem::path& file);

/// Frame k of `file`; throws std::runtime_error naming the file and frame when it is absent or
/// malformed (datasets of different lengths, missing `position`).
FrameData read_frame(const std::filesystem::path& file, int k);

} // namespace isph
