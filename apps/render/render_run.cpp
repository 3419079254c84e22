#include "render_run.hpp"
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

namespace render {

namespace fs = std::filesystem;

namespace {

/// Frame numbers A:B:STEP of n frames.
std::vector<int> select_frames(const std::string& spec, int n) {
  int a = 0, b = n - 1, step = 1;
  if (!spec.empty()) {
    std::vector<std::string> parts{""};
    for (char c : spec) {
      if (c == ':')
        parts.emplace_back();
      else
        parts.back().push_back(c);
    }
    if (parts.size() > 3) throw std::invalid_argument("--frames takes A:B:STEP");
    auto number = [&](const std::string& s, int fallback) {
      if (s.empty()) return fallback;
      std::size_t used = 0;
      const int v = std::stoi(s, &used);
      if (used != s.size()) throw std::invalid_argument("--frames: '" + s + "' is not a number");
      return v;
    };
    try {
      a = number(parts[0], 0);
      b = parts.size() > 1 ? number(parts[1], n - 1) : a;
      step = parts.size() > 2 ? number(parts[2], 1) : 1;
    } catch (const std::logic_error& e) {
      throw std::invalid_argument(fmt::format("--frames {}: {}", spec, e.what()));
    }
  }
  if (step < 1 || a < 0 || a >= n || b < a)
    throw std::invalid_argument(fmt::format(
        "--frames {}: the run has frames 0..{}; give A:B:STEP with 0 <= A <= B, STEP >= 1", spec,
        n - 1));
  std::vector<int> out;
  for (int k = a; k <= std::min(b, n - 1); k += step)
    out.push_back(k);
  return out;
}

} // namespace

std::pair<int, int> parse_size(const std::string& s) {
  const auto x = s.find('x');
  try {
    if (x != std::string::npos) {
      std::size_t u1 = 0, u2 = 0;
      const int w = std::stoi(s.substr(0, x), &u1), h = std::stoi(s.substr(x + 1), &u2);
      if (u1 == x && u2 == s.size() - x - 1) return {w, h};
    }
  } catch (const std::logic_error&) {
  }
  throw std::invalid_argument(fmt::format("--size {}: give WIDTHxHEIGHT, e.g. 1280x720", s));
}

double run_dx(const fs::path& run_dir, const isph::FrameData& first) {
  try {
    const auto node = YAML::LoadFile((run_dir / "scene.yaml").string());
    if (node["dx"]) return node["dx"].as<double>();
  } catch (const YAML::Exception&) {
  }
  const View v = frame_view(first);
  double volume = 1.0;
  const int dims = v.three_d ? 3 : 2;
  for (int a = 0; a < dims; ++a)
    volume *= std::max(v.hi[a] - v.lo[a], 1e-9);
  return std::pow(volume / std::max<std::size_t>(first.x.size(), 1), 1.0 / dims);
}

int render_run(const RenderOptions& opt) {
  Style style;
  std::vector<int> selected;
  std::vector<double> times;
  const fs::path h5 = opt.run_dir / "particles.h5";
  try {
    style.color = parse_color(opt.color);
    std::tie(style.width, style.height) = parse_size(opt.size);
    times = isph::frame_times(h5);
    selected = select_frames(opt.frames, static_cast<int>(times.size()));
  } catch (const std::invalid_argument& e) {
    fmt::print(stderr, "isph render: {}\n", e.what());
    return 2;
  } catch (const std::runtime_error& e) {
    fmt::print(stderr, "isph render: {}\n", e.what());
    return 2;
  }
  try {
    const fs::path out =
        opt.out.empty() ? fs::path("renders") / fs::absolute(opt.run_dir).filename() : opt.out;
    fs::create_directories(out);
    const auto first = isph::read_frame(h5, 0);
    const View view = frame_view(first);
    style.dx = run_dx(opt.run_dir, first);
    style.walls = opt.walls;
    if (style.color != ColorBy::Phase) { // one colour range for the whole sequence
      double hi = 0.0;
      for (int k : selected) {
        const auto f = isph::read_frame(h5, k);
        for (std::size_t i = 0; i < f.x.size(); ++i)
          if (f.phase[i] == 0 || f.phase[i] == 2 || f.phase[i] == 4)
            hi = std::max(hi, field_value(f, i, style.color));
      }
      style.value_max = hi > 0 ? hi : 1.0;
    }
    Renderer r(style.width, style.height);
    for (int k : selected) {
      const auto f = isph::read_frame(h5, k);
      write_png(out / fmt::format("frame_{:05d}.png", k), r.draw(f, view, style));
    }
    fmt::print(stderr, "isph render: {} frames -> {}\n", selected.size(), out.string());
    if (opt.movie) {
      if (std::system("command -v ffmpeg > /dev/null 2>&1") != 0) {
        fmt::print(stderr, "isph render: --movie needs ffmpeg (apt-get install ffmpeg); the PNG "
                           "frames are written\n");
        return 1;
      }
      const auto cmd = fmt::format(
          "ffmpeg -loglevel error -y -framerate 20 -pattern_type glob -i '{}/frame_*.png' -c:v "
          "libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' '{}/movie.mp4'",
          out.string(), out.string());
      if (std::system(cmd.c_str()) != 0) {
        fmt::print(stderr, "isph render: ffmpeg failed making {}/movie.mp4\n", out.string());
        return 1;
      }
      fmt::print(stderr, "isph render: movie -> {}/movie.mp4\n", out.string());
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "isph render: {}\n", e.what());
    return 1;
  }
  return 0;
}

} // namespace render
