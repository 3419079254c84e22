#pragma once
/// \file render_run.hpp
/// The `isph render` verb: PNG frames (and an MP4) of a finished or running run directory, or a
/// montage of several runs at the same times.
#include "renderer.hpp"
#include <filesystem>
#include <string>
#include <vector>

namespace render {

struct RenderOptions {
  std::vector<std::filesystem::path> run_dirs; ///< one: its frames; several: a montage
  std::filesystem::path out; ///< empty: renders/<run directory name> (renders/montage)
  std::string color = "phase";
  std::string frames; ///< "A:B:STEP" (B inclusive, any part may be empty); empty: all
  std::string size = "1280x720";
  std::string camera; ///< apply_camera(); empty: automatic
  bool movie = false;
  int walls = -1;       ///< draw the walls: 1 yes, 0 no, -1 in 2D only (in 3D they hide the flow)
  bool spheres = false; ///< 3D: the water and the soil as spheres instead of surfaces
  int profiles = -1;    ///< draw the profile lines: 1 yes, 0 no, -1 when the run wrote profiles
};

/// What every frame of one run is drawn with: its first frame (the reference of the structures'
/// poses and of the initial bed), the structures' meshes and the particle spacing.
struct RunDrawing {
  isph::FrameData first;
  std::vector<BodyMesh> meshes;
  double dx = 0.01;
  bool profiles = false;

  /// Frame f drawn with the meshes at their poses and, in 2D with `profiles`, the free surface,
  /// the bed and the initial bed over the view's x range.
  Image draw(Renderer& r, const isph::FrameData& f, const View& view, const Style& style) const;
};

/// The drawing of the run in RUN_DIR (frame 0, structures/, dx); profiles: 1 on, 0 off, -1 on when
/// the run wrote RUN_DIR/profiles. Throws std::runtime_error naming what is missing.
RunDrawing run_drawing(const std::filesystem::path& run_dir, int profiles = -1);

/// Renders the selected frames of RUN_DIR/particles.h5 to OUT/frame_NNNNN.png (NNNNN = the frame
/// number) and, with `movie`, OUT/movie.mp4 through ffmpeg; with several run directories
/// OUT/montage_NNNNN.png, the runs one above the other at the first run's frame times (each
/// run's nearest frame). Colour ranges are fixed over the selected frames (concentration: 0..1).
/// Returns a process exit code (0, 1 runtime failure, 2 bad input) after printing any error to
/// stderr.
int render_run(const RenderOptions& opt);

/// The particle spacing of a run: `dx` of RUN_DIR/scene.yaml, else estimated from frame 0.
double run_dx(const std::filesystem::path& run_dir, const isph::FrameData& first);

/// Parses "WxH"; throws std::invalid_argument otherwise.
std::pair<int, int> parse_size(const std::string& s);

} // namespace render
