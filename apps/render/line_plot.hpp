#pragma once
/// \file line_plot.hpp
/// Line plots of time series into an image (axes, ticks with values, a legend), for
/// `isph compare` and `isph report`; drawn with the frames' bitmap font, written with
/// render::write_png.
#include "font.hpp"
#include <string>
#include <vector>

namespace render {

struct Series {
  std::string name;
  std::vector<double> x, y;
};

/// A plot of `series` (each a polyline, its own colour, NaN points skipped) with the axis labels
/// and a title; both axes span the data (y from 0 when all y >= 0).
render::Image line_plot(const std::string& title, const std::string& x_label,
                        const std::string& y_label, const std::vector<Series>& series,
                        int width = 800, int height = 480);

} // namespace render
