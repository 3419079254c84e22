#pragma once
/// \file plot.hpp
/// Line plots (time series, profiles, validation curves against references) drawn by gnuplot:
/// nice tick values, axes in readable units, the legend outside the curves, a marker at every
/// data point, PNG and SVG; the gnuplot script with its data is kept beside them to restyle.
#include <filesystem>
#include <string>
#include <vector>

namespace plot {

/// One curve: `name` in the legend, points (x, y) in SI units; a NaN y breaks the line.
struct Series {
  std::string name;
  std::vector<double> x, y;
  /// true: markers alone (measured or published points); false: a line with a marker at each point
  bool markers_only = false;
};

/// An axis: what it shows and the data's SI unit (readable_unit() picks what is drawn; empty for
/// a dimensionless quantity).
struct Axis {
  std::string quantity;
  std::string unit;
};

struct Figure {
  std::string title; ///< name the case and the resolution
  Axis x, y;
  std::vector<Series> series;
  bool y_from_zero = true; ///< the y axis starts at 0 when every y is at least 0
  int width = 960, height = 540;
};

/// How curve k of a figure is drawn: one of 8 colours in turn, and each further round of 8 another
/// dash and another marker for each colour, so that no two curves of a figure look alike: (colour,
/// dash) differs for any number of curves, (colour, marker), what tells markers-only series
/// apart, for the first 112.
struct CurveStyle {
  const char* colour; ///< "#RRGGBB"
  int marker;         ///< gnuplot's point type
  std::string dash;   ///< gnuplot's dash type: "1" solid, "2" to "5", then "(L, 6)"
};
CurveStyle curve_style(std::size_t k);

/// Writes `stem`.png, `stem`.svg and `stem`.gp (the script, data included) and runs gnuplot on
/// the script; std::runtime_error with gnuplot's message when it is missing or fails.
void write_figure(const Figure& figure, const std::filesystem::path& stem);

} // namespace plot
