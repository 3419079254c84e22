#pragma once
/// \file renderer.hpp
/// Off-screen OSMesa renderer of particle frames: no X server, no DISPLAY.
#include "isph/io/frame_reader.hpp"
#include "isph/io/profiles.hpp"
#include "structures.hpp"
#include "text.hpp"
#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

namespace render {

/// What colours the particles: their phase; or, over the phases it applies to, the speed |v|
/// [m/s] and the pressure [Pa] (water and soil), the soil concentration c (water and soil) or the
/// von Mises stress [Pa] (elastic soil); the other phases keep their phase colours.
enum class ColorBy { Phase, Velocity, Pressure, Concentration, Stress };

/// "phase" | "velocity" | "pressure" | "concentration" | "stress"; throws std::invalid_argument
/// naming the choices otherwise.
ColorBy parse_color(const std::string& word);

/// Whether a particle of phase `phase` (isph::Phase number) is coloured by the field of `c`.
bool coloured_by_field(int phase, ColorBy c);

/// The region a camera frames (the bounding box of the first frame by default, so that every
/// frame of a run is framed alike); 2D when every z is 0 (orthographic, y up), else 3D
/// (perspective, z up, seen from the azimuth and elevation, the box's corners fitting the view at
/// zoom 1).
struct View {
  bool three_d = false;
  std::array<double, 3> lo{0, 0, 0}, hi{1, 1, 1};
  double azimuth_deg = -30.0;  ///< 3D: about z, from the -y side (0: looking along +y)
  double elevation_deg = 25.0; ///< 3D: above the horizontal
  double zoom = 1.0;           ///< 3D: > 1 closer
};
View frame_view(const isph::FrameData& f);

/// The top of the flow in frame `f` (heights: y in 2D, z in 3D): the 99.8th percentile of its
/// water and soil particles' heights, so that a splash's spray does not count, or the top of its
/// structures and elastic soil where higher; -inf when it has none of them.
double flow_top(const isph::FrameData& f, bool three_d);

/// The region a camera frames: across (x; x and y in 3D) every particle of `first`, the flume
/// with its walls (without them where they are not drawn); up from its lowest particle to `top`
/// (the highest flow_top() of the frames drawn), not to the top of walls that stand higher than
/// the flow ever comes.
View flow_view(const isph::FrameData& first, double top, bool walls_drawn);

/// The smallest region holding both (the camera of `a`).
View united(View a, const View& b);

/// A camera given as text: "lo_x,lo_y:hi_x,hi_y" (2D, or with z: a 3D box) frames that region;
/// "azimuth,elevation[,zoom]" (degrees) turns the 3D camera. Applied to `v`; throws
/// std::invalid_argument saying what is expected otherwise.
void apply_camera(View& v, const std::string& spec);

/// A structure's mesh where it stands in the frame drawn.
struct PosedMesh {
  int body = 0; ///< the scene body (its particles are not drawn)
  const geom::TriangleMesh* mesh = nullptr;
  Pose pose;
};

/// Lines drawn over a 2D image: the free surface and the bed of the frame, and the bed at t = 0
/// (isph::height_profile()); empty profiles are not drawn.
struct ProfileOverlay {
  isph::HeightProfile surface_and_bed, initial;
  /// The free surface's line breaks where neighbouring points lie farther apart (profile_line()).
  double surface_gap = INFINITY;
};

struct Style {
  int width = 1280, height = 720;
  ColorBy color = ColorBy::Phase;
  double dx = 0.01;                    ///< particle spacing [m]: the sprite diameter
  double value_min = 0, value_max = 1; ///< colour-bar range of velocity / pressure
  bool walls = true;                   ///< draw wall particles (grey)
  bool legend = true; ///< the legend band at the right; false: none (a montage draws one for all)
  bool surfaces =
      true; ///< 3D: the water and the soil drawn as surfaces (particle_surface()), not spheres
};

/// Whether walls are drawn for the choice `walls` (1 yes, 0 no, -1 as the dimension has it: drawn
/// in 2D, hidden in 3D, where they would hide the flow).
inline bool walls_drawn(int walls, bool three_d) {
  return walls < 0 ? !three_d : walls == 1;
}

/// The units of the colour bar of `c`, e.g. "speed [m/s]".
const char* field_title(ColorBy c);

/// The field value a particle is coloured by; 0 for phase colouring. Throws
/// std::invalid_argument when the frame lacks the field (runs written before it existed).
double field_value(const isph::FrameData& f, std::size_t i, ColorBy c);

/// Width [px] of the band at the right of each image that holds the legend: the phase legend's
/// swatch, gap and longest name ("elastic soil", 106 px at 20 px) with a margin.
inline constexpr int legend_width = 200;

class Renderer {
public:
  /// Creates an OSMesa context of width x height; throws std::runtime_error when it cannot, or
  /// when GL reports no renderer (a libGL linked before OSMesa draws nothing).
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// GL_RENDERER of the context (llvmpipe with Mesa).
  std::string gl_renderer() const;

  /// Draws one frame: particles as sprites (shaded spheres in 3D, flat discs in 2D) coloured per
  /// `style`, the structures from their meshes where given (their particles then hidden: in 2D
  /// the mesh seen along z, which is the section of the prisms 2D scenes use), the profile lines
  /// (2D), the simulated time and a legend (colour bar with values and units, or phases).
  Image draw(const isph::FrameData& f, const View& view, const Style& style,
             const std::vector<PosedMesh>& meshes = {}, const ProfileOverlay* profiles = nullptr);

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes `img` as an 8-bit RGB PNG (libpng, no time chunk: the same image gives the same bytes).
/// Throws std::runtime_error naming the file when it cannot be written.
void write_png(const std::filesystem::path& file, const Image& img);

} // namespace render
