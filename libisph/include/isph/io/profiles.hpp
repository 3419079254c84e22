#pragma once
/// \file profiles.hpp
/// Free-surface and bed profiles of a run along the flume (x), and what they give: the wave front
/// and the eroded area. Measurements of the particle store; no physics.
#include "isph/core/particles.hpp"
#include "isph/io/frame_reader.hpp"
#include <vector>

namespace isph {

/// Heights over bins of width `bin` along x from x_lo: in each bin the top of the continuous column
/// of fluid (water and soil) and of soil, each followed up from its lowest particle until a gap of
/// more than 2 dx (so that spray and suspended grains above a gap do not count), plus dx / 2 (the
/// particle's own extent). NaN where a bin holds no such particle. Heights are along axis `up`
/// (the axis of gravity); in 3D the third axis, across the flume, is pooled.
struct HeightProfile {
  double x_lo = 0.0, bin = 0.0;
  std::vector<double> surface; ///< free surface [m]
  std::vector<double> bed;     ///< top of the soil (the water-soil interface, or the dry bed) [m]
  std::vector<double> base;    ///< bottom of the lowest fluid particle [m]
  std::vector<int> water;      ///< water particles in the bin's column
  std::vector<int> soil;       ///< soil particles in the bin's column, above a gap or not

  double x(std::size_t b) const { return x_lo + (b + 0.5) * bin; }
};

template <int D>
HeightProfile height_profile(const Particles<D>& P, double x_lo, double x_hi, double bin, double dx,
                             int up = 1);
/// The same of a frame read back from a run (FrameData: phases as numbers of isph::Phase).
HeightProfile height_profile(const FrameData& f, double x_lo, double x_hi, double bin, double dx,
                             int up = 1);

/// The wave front: the right edge of the last bin whose water column (above the bed, or above the
/// floor where there is no soil) is at least dx deep, with the bin before it too (a single spray
/// bin ahead of the wave does not count). x_lo if there is none.
double front_position(const HeightProfile& now, double dx);

/// Eroded and deposited area [m^2] between an initial and a current bed: the integrals of
/// max(0, bed0 - bed) and max(0, bed - bed0) over the bins where both are defined.
struct BedChange {
  double eroded = 0.0, deposited = 0.0;
  double max_depth = 0.0; ///< largest bed0 - bed [m]
};
BedChange bed_change(const HeightProfile& initial, const HeightProfile& now);

/// Soil lost from each bin's column as a depth [m]: its initial soil thickness (bed0 - base0)
/// times the fraction of its soil particles gone; negative where soil was deposited. Unlike
/// bed_change(), a water lens opened inside the bed (under a slab lifting off it) is no scour:
/// the column's soil is all still there, where the bed's top, read at the lens, would drop by the
/// whole depth above it. The same integrals and largest depth as bed_change(), over the bins that
/// held soil at first.
BedChange soil_loss(const HeightProfile& initial, const HeightProfile& now);

} // namespace isph
