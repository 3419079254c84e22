#define GL_GLEXT_PROTOTYPES
#include "renderer.hpp"
#include "legend.hpp"
#include "palette.hpp"
#include "profile_line.hpp"
#include "surface.hpp"
#include "text.hpp"
#include <Eigen/Geometry>
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <png.h>
#include <stdexcept>
#include <unordered_map>

namespace render {

namespace {

const char* vertex_shader = R"(#version 120
uniform float point_scale;
uniform int perspective;
void main() {
  vec4 eye = gl_ModelViewMatrix * gl_Vertex;
  gl_Position = gl_ProjectionMatrix * eye;
  gl_PointSize = perspective == 1 ? point_scale / -eye.z : point_scale;
  gl_FrontColor = gl_Color;
}
)";

// Discs; in 3D shaded as spheres lit from the viewer.
const char* fragment_shader = R"(#version 120
uniform int shade;
void main() {
  vec2 q = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(q, q);
  if (r2 > 1.0) discard;
  float light = shade == 1 ? 0.35 + 0.65 * sqrt(1.0 - r2) : 1.0;
  gl_FragColor = vec4(gl_Color.rgb * light, 1.0);
}
)";

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(fmt::format("renderer: shader does not compile: {}", log));
  }
  return s;
}

} // namespace

ColorBy parse_color(const std::string& word) {
  if (word == "phase") return ColorBy::Phase;
  if (word == "velocity") return ColorBy::Velocity;
  if (word == "pressure") return ColorBy::Pressure;
  if (word == "concentration") return ColorBy::Concentration;
  if (word == "stress") return ColorBy::Stress;
  throw std::invalid_argument(fmt::format(
      "colour '{}' is not available: choose phase, velocity, pressure, concentration or stress",
      word));
}

bool coloured_by_field(int phase, ColorBy c) {
  const auto ph = static_cast<isph::Phase>(phase);
  switch (c) {
  case ColorBy::Velocity:
  case ColorBy::Pressure:
    return isph::is_fluid(ph);
  case ColorBy::Concentration:
    return ph == isph::Phase::Water || ph == isph::Phase::Soil;
  case ColorBy::Stress:
    return ph == isph::Phase::ElasticSoil;
  case ColorBy::Phase:
    break;
  }
  return false;
}

const char* field_title(ColorBy c) {
  switch (c) {
  case ColorBy::Velocity:
    return "speed [m/s]";
  case ColorBy::Pressure:
    return "pressure [Pa]";
  case ColorBy::Concentration:
    return "soil fraction";
  case ColorBy::Stress:
    return "von Mises [Pa]";
  case ColorBy::Phase:
    break;
  }
  return "";
}

double field_value(const isph::FrameData& f, std::size_t i, ColorBy c) {
  switch (c) {
  case ColorBy::Velocity:
    return std::sqrt(f.v[i][0] * f.v[i][0] + f.v[i][1] * f.v[i][1] + f.v[i][2] * f.v[i][2]);
  case ColorBy::Pressure:
    return f.p[i];
  case ColorBy::Concentration:
    if (f.concentration.size() != f.x.size())
      throw std::invalid_argument("the run has no concentration field (written before it was)");
    return f.concentration[i];
  case ColorBy::Stress: {
    if (f.stress.size() != f.x.size())
      throw std::invalid_argument("the run has no stress field (written before it was)");
    const auto& s = f.stress[i]; // xx, yy, zz, xy, yz, xz
    const double d = (s[0] - s[1]) * (s[0] - s[1]) + (s[1] - s[2]) * (s[1] - s[2]) +
                     (s[2] - s[0]) * (s[2] - s[0]);
    return std::sqrt(0.5 * d + 3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
  }
  case ColorBy::Phase:
    break;
  }
  return 0.0;
}

struct Renderer::Impl {
  OSMesaContext ctx = nullptr;
  int width, height;
  std::vector<std::uint8_t> buffer; // RGBA, bottom row first
  GLuint program = 0;
};

Renderer::Renderer(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width < 64 || height < 64 || width > 8192 || height > 8192)
    throw std::runtime_error(
        fmt::format("renderer: image size {}x{} outside 64..8192 pixels", width, height));
  auto& I = *impl_;
  I.width = width;
  I.height = height;
  I.buffer.assign(std::size_t(width) * height * 4, 0);
  I.ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!I.ctx) throw std::runtime_error("renderer: OSMesa could not create a context");
  if (!OSMesaMakeCurrent(I.ctx, I.buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("renderer: OSMesa could not bind the frame buffer");
  if (!glGetString(GL_RENDERER))
    throw std::runtime_error("renderer: GL reports no renderer (libGL linked before OSMesa?)");
  I.program = glCreateProgram();
  glAttachShader(I.program, compile(GL_VERTEX_SHADER, vertex_shader));
  glAttachShader(I.program, compile(GL_FRAGMENT_SHADER, fragment_shader));
  glLinkProgram(I.program);
  GLint ok = 0;
  glGetProgramiv(I.program, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("renderer: shader program does not link");
}

Renderer::~Renderer() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

std::string Renderer::gl_renderer() const {
  const auto* s = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return s ? s : "";
}

namespace {

/// A height profile drawn as its pieces (profile_line(), broken beyond `max_gap`), at depth z.
void draw_profile_line(const isph::HeightProfile& h, const std::vector<double>& height,
                       double max_gap, const RGB& colour, float width, double z) {
  glLineWidth(width);
  glColor3ub(colour[0], colour[1], colour[2]);
  for (const auto& piece : profile_line(h, height, max_gap)) {
    glBegin(GL_LINE_STRIP);
    for (const auto& p : piece)
      glVertex3d(p[0], p[1], z);
    glEnd();
  }
}

/// The phases drawn as surfaces in 3D (Style::surfaces): the water and the Bingham soil.
bool drawn_as_surface(int phase) {
  return phase == static_cast<int>(isph::Phase::Water) ||
         phase == static_cast<int>(isph::Phase::Soil);
}

/// For each vertex of `m`, the nearest of the particles `at` (indices into f), searched in cells
/// of dx around the vertex, ring after ring until one holds a particle (the surface stands 0.85 dx
/// beyond the outermost particles, within the first ring or two).
std::vector<std::size_t> nearest_particles(const geom::TriangleMesh& m, const isph::FrameData& f,
                                           const std::vector<std::size_t>& at, double dx) {
  const auto cell = [&](const std::array<double, 3>& p, int a) {
    return static_cast<std::int64_t>(std::floor(p[a] / dx));
  };
  const auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791);
  };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  for (const std::size_t i : at)
    cells[key(cell(f.x[i], 0), cell(f.x[i], 1), cell(f.x[i], 2))].push_back(i);
  std::vector<std::size_t> out(m.vertices.size(), at.front());
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    const auto& p = m.vertices[v];
    double best = INFINITY;
    for (int ring = 1; ring <= 3 && !std::isfinite(best); ++ring)
      for (std::int64_t i = cell(p, 0) - ring; i <= cell(p, 0) + ring; ++i)
        for (std::int64_t j = cell(p, 1) - ring; j <= cell(p, 1) + ring; ++j)
          for (std::int64_t k = cell(p, 2) - ring; k <= cell(p, 2) + ring; ++k) {
            const auto it = cells.find(key(i, j, k));
            if (it == cells.end()) continue;
            for (const std::size_t q : it->second) {
              double d = 0.0;
              for (int a = 0; a < 3; ++a)
                d += (f.x[q][a] - p[a]) * (f.x[q][a] - p[a]);
              if (d < best) best = d, out[v] = q;
            }
          }
  }
  return out;
}

/// The surface of phase `ph`'s particles (particle_surface()), each vertex coloured as its
/// nearest particle would be and lit from the viewer by its normal (the faces' normals summed).
void draw_surface(const isph::FrameData& f, int ph, const Style& style,
                  const Eigen::Vector3d& to_viewer) {
  std::vector<std::size_t> at;
  std::vector<std::array<double, 3>> x;
  for (std::size_t i = 0; i < f.x.size(); ++i)
    if (f.phase[i] == ph) at.push_back(i), x.push_back(f.x[i]);
  const geom::TriangleMesh m = particle_surface(x, style.dx);
  if (m.faces.empty()) return;
  std::vector<Eigen::Vector3d> normal(m.vertices.size(), Eigen::Vector3d::Zero());
  const auto vertex = [&](std::uint32_t v) {
    return Eigen::Vector3d(m.vertices[v][0], m.vertices[v][1], m.vertices[v][2]);
  };
  for (const auto& t : m.faces) {
    const Eigen::Vector3d n = (vertex(t[1]) - vertex(t[0])).cross(vertex(t[2]) - vertex(t[0]));
    for (const auto v : t)
      normal[v] += n;
  }
  const bool by_field = coloured_by_field(ph, style.color);
  const std::vector<std::size_t> nearest =
      by_field ? nearest_particles(m, f, at, style.dx) : std::vector<std::size_t>{};
  const double range = style.value_max - style.value_min;
  std::vector<float> xyz;
  std::vector<std::uint8_t> rgb;
  xyz.reserve(3 * m.vertices.size());
  rgb.reserve(3 * m.vertices.size());
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    const RGB c =
        by_field
            ? colormap(range > 0
                           ? (field_value(f, nearest[v], style.color) - style.value_min) / range
                           : 0.0)
            : phase_colours[ph];
    const double n = normal[v].norm();
    const double light = n > 0 ? 0.35 + 0.65 * std::abs(normal[v].dot(to_viewer) / n) : 0.35;
    for (int a = 0; a < 3; ++a) {
      xyz.push_back(static_cast<float>(m.vertices[v][a]));
      rgb.push_back(static_cast<std::uint8_t>(std::lround(c[a] * light)));
    }
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, xyz.data());
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, rgb.data());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(3 * m.faces.size()), GL_UNSIGNED_INT,
                 m.faces.data());
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
}

} // namespace

Image Renderer::draw(const isph::FrameData& f, const View& view, const Style& style,
                     const std::vector<PosedMesh>& meshes, const ProfileOverlay* profiles) {
  auto& I = *impl_;
  if (style.width != I.width || style.height != I.height)
    throw std::runtime_error("renderer: style size differs from the context's");
  OSMesaMakeCurrent(I.ctx, I.buffer.data(), GL_UNSIGNED_BYTE, I.width, I.height);
  // The particle area leaves a band on the right for the legend.
  const int plot_w = I.width - (style.legend ? legend_width : 0), plot_h = I.height;
  glViewport(0, 0, plot_w, plot_h);
  glClearColor(1, 1, 1, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_VERTEX_PROGRAM_POINT_SIZE);
  glEnable(GL_POINT_SPRITE);
  glUseProgram(I.program);

  const double cx = 0.5 * (view.lo[0] + view.hi[0]), cy = 0.5 * (view.lo[1] + view.hi[1]),
               cz = 0.5 * (view.lo[2] + view.hi[2]);
  const double margin = 2.0 * style.dx;
  const double sx = view.hi[0] - view.lo[0] + 2 * margin, sy = view.hi[1] - view.lo[1] + 2 * margin,
               sz = view.hi[2] - view.lo[2] + 2 * margin;
  const double aspect = double(plot_w) / plot_h;
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  double point_scale;
  // 3D: the unit vector from the scene towards the viewer, for the meshes' shading.
  Eigen::Vector3d to_viewer = Eigen::Vector3d::UnitZ();
  if (!view.three_d) {
    // Orthographic, the box fitted to the plot area at equal scale on both axes.
    const double half_w = 0.5 * std::max(sx, sy * aspect), half_h = half_w / aspect;
    glMatrixMode(GL_PROJECTION);
    glOrtho(cx - half_w, cx + half_w, cy - half_h, cy + half_h, -1, 1);
    // Discs of 1.5 dx: a square lattice of them leaves no gap (needs > sqrt 2).
    point_scale = std::max(2.0, style.dx * plot_w / (2 * half_w) * 1.5);
  } else {
    // Perspective from the azimuth and elevation; y up in the image is the scene's z. The camera
    // stands back just far enough for the box's eight corners to fit the plot area across and
    // up (a bounding sphere fitted to the height left a long flume small in a wide image).
    // The turn from the scene to the camera: z up, then the azimuth about it and the elevation.
    const Eigen::Matrix3d turn =
        (Eigen::AngleAxisd((view.elevation_deg - 90.0) * M_PI / 180.0, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(view.azimuth_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()))
            .toRotationMatrix();
    const double fov = 35.0 * M_PI / 180.0, tan_half = std::tan(0.5 * fov);
    const auto corner = [&](int k) {
      return Eigen::Vector3d(turn * Eigen::Vector3d((k & 1 ? 0.5 : -0.5) * sx,
                                                    (k & 2 ? 0.5 : -0.5) * sy,
                                                    (k & 4 ? 0.5 : -0.5) * sz));
    };
    double dist = 0.0, z_front = -INFINITY, z_back = INFINITY;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d e = corner(k);
      dist = std::max(dist, e.z() + std::max(std::abs(e.x()) / (tan_half * aspect),
                                             std::abs(e.y()) / tan_half));
      z_front = std::max(z_front, e.z());
      z_back = std::min(z_back, e.z());
    }
    // The corners seen from there fill less than the field of view (an oblique box's outline is
    // no rectangle about its centre): the frustum is narrowed onto their projection, centred on
    // it, and the zoom narrows it further.
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d e = corner(k);
      const double d = dist - e.z();
      x0 = std::min(x0, e.x() / d), x1 = std::max(x1, e.x() / d);
      y0 = std::min(y0, e.y() / d), y1 = std::max(y1, e.y() / d);
    }
    const double half = std::max(0.5 * (x1 - x0), 0.5 * (y1 - y0) * aspect) / view.zoom;
    const double mx = 0.5 * (x0 + x1), my = 0.5 * (y0 + y1);
    const double depth = z_front - z_back;
    const double near = 0.5 * (dist - z_front), far = dist - z_back + 0.1 * depth;
    glMatrixMode(GL_PROJECTION);
    glFrustum(near * (mx - half), near * (mx + half), near * (my - half / aspect),
              near * (my + half / aspect), near, far);
    glMatrixMode(GL_MODELVIEW);
    glTranslated(0, 0, -dist);
    glMultMatrixd(Eigen::Affine3d(turn).matrix().data()); // column-major, as GL reads it
    glTranslated(-cx, -cy, -cz);
    to_viewer = turn.transpose() * Eigen::Vector3d::UnitZ();
    point_scale = style.dx * plot_h / (2 * half / aspect) * 1.1;
  }
  glUniform1f(glGetUniformLocation(I.program, "point_scale"), static_cast<float>(point_scale));
  glUniform1i(glGetUniformLocation(I.program, "perspective"), view.three_d ? 1 : 0);
  glUniform1i(glGetUniformLocation(I.program, "shade"), view.three_d ? 1 : 0);

  std::vector<char> meshed;
  for (const auto& m : meshes)
    if (m.body >= 0) {
      if (meshed.size() <= std::size_t(m.body)) meshed.resize(m.body + 1, 0);
      meshed[m.body] = 1;
    }
  const int structure = static_cast<int>(isph::Phase::Structure);
  const bool surfaces = view.three_d && style.surfaces;
  std::vector<float> xyz;
  std::vector<std::uint8_t> rgb;
  xyz.reserve(3 * f.x.size());
  rgb.reserve(3 * f.x.size());
  const double range = style.value_max - style.value_min;
  for (std::size_t i = 0; i < f.x.size(); ++i) {
    const int ph = std::clamp(f.phase[i], 0, phase_count - 1);
    if (ph == 1 && !style.walls) continue;
    if (surfaces && drawn_as_surface(ph)) continue;
    if (ph == structure && i < f.body.size() && f.body[i] < meshed.size() && meshed[f.body[i]])
      continue;
    RGB c = phase_colours[ph];
    if (coloured_by_field(ph, style.color))
      c = colormap(range > 0 ? (field_value(f, i, style.color) - style.value_min) / range : 0.0);
    for (int a = 0; a < 3; ++a) {
      xyz.push_back(static_cast<float>(f.x[i][a]));
      rgb.push_back(c[a]);
    }
    // 2D: walls behind the fluid.
    if (!view.three_d) xyz.back() = ph == 1 ? -0.5f : 0.0f;
  }
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_COLOR_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, xyz.data());
  glColorPointer(3, GL_UNSIGNED_BYTE, 0, rgb.data());
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(xyz.size() / 3));
  glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);

  glUseProgram(0);
  if (surfaces)
    for (const int ph : {static_cast<int>(isph::Phase::Water), static_cast<int>(isph::Phase::Soil)})
      draw_surface(f, ph, style, to_viewer);

  // Structures: triangles at their pose; in 2D flat, in front of the particles, in 3D lit from
  // the viewer.
  glBegin(GL_TRIANGLES);
  for (const auto& m : meshes) {
    if (!m.mesh) continue;
    for (const auto& face : m.mesh->faces) {
      Eigen::Vector3d q[3];
      for (int k = 0; k < 3; ++k) {
        const auto& v = m.mesh->vertices[face[k]];
        q[k] = m.pose.R * Eigen::Vector3d(v[0], v[1], v[2]) + m.pose.t;
      }
      double light = 1.0;
      if (view.three_d) {
        const Eigen::Vector3d n = (q[1] - q[0]).cross(q[2] - q[0]);
        light = n.norm() > 0 ? 0.35 + 0.65 * std::abs(n.normalized().dot(to_viewer)) : 0.35;
      }
      const RGB& c = phase_colours[structure];
      glColor3d(c[0] / 255.0 * light, c[1] / 255.0 * light, c[2] / 255.0 * light);
      for (int k = 0; k < 3; ++k)
        glVertex3d(q[k][0], q[k][1], view.three_d ? q[k][2] : 0.5);
    }
  }
  glEnd();
  if (profiles && !view.three_d) {
    // The initial bed behind the current lines where they coincide.
    const double joined = INFINITY; // the beds: soil, a continuous body
    draw_profile_line(profiles->initial, profiles->initial.bed, joined, {120, 120, 120}, 1.5f, 0.7);
    draw_profile_line(profiles->surface_and_bed, profiles->surface_and_bed.surface,
                      profiles->surface_gap, surface_line, 2.0f, 0.8);
    draw_profile_line(profiles->surface_and_bed, profiles->surface_and_bed.bed, joined, bed_line,
                      2.0f, 0.8);
  }
  glFinish();

  Image img;
  img.width = I.width;
  img.height = I.height;
  img.rgb.assign(std::size_t(I.width) * I.height * 3, 255);
  for (int r = 0; r < I.height; ++r)
    for (int q = 0; q < plot_w; ++q)
      for (int a = 0; a < 3; ++a)
        img.rgb[3 * (std::size_t(r) * I.width + q) + a] =
            I.buffer[4 * (std::size_t(I.height - 1 - r) * I.width + q) + a];

  const int label = label_pixels(I.height);
  draw_label(img, 12, 8, fmt::format("t = {:.3f} s", f.time), label * 4 / 3, ink.data());
  if (style.legend) draw_legend(img, plot_w, style, phases_shown({&f}, style));
  return img;
}

void write_png(const std::filesystem::path& file, const Image& img) {
  const auto tmp = file.string() + ".tmp";
  std::FILE* fp = std::fopen(tmp.c_str(), "wb");
  if (!fp) throw std::runtime_error(fmt::format("{}: cannot be written", file.string()));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(fp);
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: PNG encoding failed", file.string()));
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, img.width, img.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int r = 0; r < img.height; ++r)
    png_write_row(png, img.rgb.data() + 3 * std::size_t(r) * img.width);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fclose(fp) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(fmt::format("{}: cannot be written", file.string()));
  }
  std::filesystem::rename(tmp, file);
}

} // namespace render
