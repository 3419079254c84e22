// Plots through gnuplot: the axis units chosen to read at a glance, and a figure of a known series
// read back from its SVG (the ticks' values, the legend's entries and place, the markers).
#include "plot.hpp"
#include "readable_unit.hpp"
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <regex>
#include <set>

namespace fs = std::filesystem;

TEST(ReadableUnit, ScalesEachFamilyToItsLargestUnitAboveOne) {
  const auto area = plot::readable_unit("m^2", 1.2e-3);
  EXPECT_EQ(area.label, "cm²");
  EXPECT_DOUBLE_EQ(area.factor, 1e4);
  EXPECT_EQ(plot::readable_unit("m^2/m", 5.9e-4).label, "cm²/m");
  EXPECT_EQ(plot::readable_unit("m", 0.35).label, "cm");
  EXPECT_EQ(plot::readable_unit("m", 0.004).label, "mm");
  EXPECT_EQ(plot::readable_unit("m", 3.2).label, "m");
  EXPECT_EQ(plot::readable_unit("Pa", 2.5e4).label, "kPa");
  EXPECT_EQ(plot::readable_unit("Pa", 0.3).label, "Pa"); // the smallest when none reaches 1
  EXPECT_EQ(plot::readable_unit("N/m", 1500).label, "kN/m");
  EXPECT_EQ(plot::readable_unit("N m/m", 20).label, "N m/m");
  EXPECT_EQ(plot::readable_unit("m/s", 2.0).label, "m/s");
  const auto angle = plot::readable_unit("rad", 0.078);
  EXPECT_EQ(angle.label, "°");
  EXPECT_NEAR(angle.factor * M_PI, 180.0, 1e-12);
  EXPECT_EQ(plot::readable_unit("p/(rho g H)", 3).label, "p/(rho g H)");
  EXPECT_DOUBLE_EQ(plot::readable_unit("", 3).factor, 1.0);
}

namespace {

struct SvgText {
  double x, y;
  std::string anchor; ///< "start", "middle" (the x axis' ticks) or "end" (the y axis')
  std::string text;
};

/// Every text of a gnuplot SVG with the position of its group.
std::vector<SvgText> svg_texts(const fs::path& file) {
  std::ifstream in(file);
  const std::string svg{std::istreambuf_iterator<char>(in), {}};
  const std::regex text(
      R"re(<g transform="translate\(([-0-9.]+),([-0-9.]+)\)[^>]*text-anchor="(\w+)">\s*<text>([^<]*)</text>)re");
  std::vector<SvgText> out;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator();
       ++it)
    out.push_back({std::stod((*it)[1]), std::stod((*it)[2]), (*it)[3], (*it)[4]});
  return out;
}

const SvgText* find(const std::vector<SvgText>& texts, const std::string& s) {
  for (const auto& t : texts)
    if (t.text == s) return &t;
  return nullptr;
}

} // namespace

TEST(Plot, KnownSeriesHasNiceTicksAndItsLegendOutside) {
  const fs::path dir = fs::temp_directory_path() / "isph_plot_test";
  fs::remove_all(dir);
  plot::Figure f;
  f.title = "scour area behind the structure: 2 designs, 2D, dx = 0.01 m";
  f.x = {"time", "s"};
  f.y = {"scour area", "m^2"};
  plot::Series a{"extended structure foundation", {}, {}}, b{"wedge", {}, {}};
  for (int k = 0; k <= 20; ++k) {
    a.x.push_back(0.1 * k), a.y.push_back(6e-5 * k); // up to 12 cm²
    b.x.push_back(0.1 * k), b.y.push_back(2e-5 * k);
  }
  f.series = {a, b};
  plot::write_figure(f, dir / "scour_area");
  for (const char* ext : {".png", ".svg", ".gp"})
    EXPECT_TRUE(fs::exists(dir / (std::string("scour_area") + ext))) << ext;
  const auto texts = svg_texts(dir / "scour_area.svg");
  ASSERT_NE(find(texts, f.title), nullptr);
  ASSERT_NE(find(texts, "scour area [cm²]"), nullptr);
  ASSERT_NE(find(texts, "time [s]"), nullptr);
  // The y ticks: the numbers left of the axis, evenly spaced values 0, 2, 4, ... up to 12 or more.
  std::vector<double> y_ticks, x_ticks;
  double right = 0.0; // the rightmost x tick: the plot's right edge
  for (const auto& t : texts) {
    char* end = nullptr;
    const double v = std::strtod(t.text.c_str(), &end);
    if (end == t.text.c_str() || *end != '\0') continue;
    if (t.anchor == "end") y_ticks.push_back(v);
    if (t.anchor == "middle") x_ticks.push_back(v), right = std::max(right, t.x);
  }
  ASSERT_FALSE(x_ticks.empty());
  EXPECT_DOUBLE_EQ(x_ticks.front(), 0.0);
  EXPECT_DOUBLE_EQ(x_ticks.back(), 2.0); // the x axis spans the data
  ASSERT_GE(y_ticks.size(), 4u);
  const double step = y_ticks[1] - y_ticks[0];
  for (std::size_t k = 1; k < y_ticks.size(); ++k)
    EXPECT_NEAR(y_ticks[k] - y_ticks[k - 1], step, 1e-9);
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step)));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
              std::abs(mantissa - 2.5) < 1e-9 || std::abs(mantissa - 5) < 1e-9)
      << "tick step " << step;
  EXPECT_DOUBLE_EQ(y_ticks.front(), 0.0);
  EXPECT_GE(y_ticks.back(), 12.0);
  // The legend: both names whole, right of the plot's area.
  for (const char* name : {"extended structure foundation", "wedge"}) {
    const SvgText* entry = find(texts, name);
    ASSERT_NE(entry, nullptr) << name;
    EXPECT_GT(entry->x, right) << name;
    EXPECT_LT(entry->x, f.width - 100) << name;
  }
  // A marker at each of the 21 points of both curves, and one in each legend entry.
  std::ifstream in(dir / "scour_area.svg");
  const std::string svg{std::istreambuf_iterator<char>(in), {}};
  const std::regex marker(R"re(<use xlink:href='#gpPt\d+' transform='translate)re");
  const auto markers = static_cast<std::size_t>(
      std::distance(std::sregex_iterator(svg.begin(), svg.end(), marker), std::sregex_iterator()));
  EXPECT_EQ(markers, 2u * 21 + 2);
  fs::remove_all(dir);
}

TEST(Plot, MissingGnuplotIsAClearError) {
  const std::string path = std::getenv("PATH");
  setenv("PATH", "/nonexistent", 1);
  plot::Figure f;
  f.series = {{"a", {0, 1}, {0, 1}}};
  try {
    plot::write_figure(f, fs::temp_directory_path() / "isph_plot_no_gnuplot" / "p");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot-nox"), std::string::npos) << e.what();
  }
  setenv("PATH", path.c_str(), 1);
  fs::remove_all(fs::temp_directory_path() / "isph_plot_no_gnuplot");
}

TEST(Plot, NoTwoCurvesLookAlikeWhateverTheirNumber) {
  // 50 designs' curves and 30 published series of points in one figure: every line differs from
  // every other in colour or dash, every markers-only series in colour or marker (as gnuplot is
  // told in the script, which it must accept), and the first eight by colour alone.
  const fs::path dir = fs::temp_directory_path() / "isph_plot_styles_test";
  fs::remove_all(dir);
  plot::Figure f;
  f.title = "50 designs";
  f.x = {"time", "s"};
  f.y = {"scour area", "m^2"};
  for (int k = 0; k < 80; ++k) {
    plot::Series s{"design " + std::to_string(k), {0.0, 1.0}, {1e-4 * k, 2e-4 * k}, k >= 50};
    f.series.push_back(s);
  }
  plot::write_figure(f, dir / "many");
  ASSERT_TRUE(fs::exists(dir / "many.png"));
  std::ifstream in(dir / "many.gp");
  const std::string gp{std::istreambuf_iterator<char>(in), {}};
  const std::regex line(
      R"re(with linespoints lw 2 dt (\S+|\([^)]*\)) pt (\d+) .*lc rgb '(#[0-9A-F]{6})')re");
  const std::regex points(R"re(with points pt (\d+) ps [0-9.]+ lc rgb '(#[0-9A-F]{6})')re");
  std::set<std::string> lines, markers, colours;
  for (auto it = std::sregex_iterator(gp.begin(), gp.end(), line); it != std::sregex_iterator();
       ++it) {
    lines.insert((*it)[3].str() + " " + (*it)[1].str());
    if (lines.size() <= 8) colours.insert((*it)[3]);
  }
  for (auto it = std::sregex_iterator(gp.begin(), gp.end(), points); it != std::sregex_iterator();
       ++it)
    markers.insert((*it)[2].str() + " " + (*it)[1].str());
  EXPECT_EQ(lines.size(), 50u);
  EXPECT_EQ(markers.size(), 30u);
  EXPECT_EQ(colours.size(), 8u);
  // The style rule itself, far beyond a figure's worth of curves.
  std::set<std::string> looks, point_looks;
  for (std::size_t k = 0; k < 112; ++k) {
    const auto s = plot::curve_style(k);
    looks.insert(std::string(s.colour) + " " + s.dash);
    point_looks.insert(std::string(s.colour) + " " + std::to_string(s.marker));
  }
  EXPECT_EQ(looks.size(), 112u);
  EXPECT_EQ(point_looks.size(), 112u);
  fs::remove_all(dir);
}
