#pragma once
/// \file material_interface.hpp
/// Where the water-soil interface lies, seen from each fluid particle: the soil volume fraction
/// (Eq. 22), the signed distance to the interface and its normal. pair_density() uses them to give
/// a pair that straddles the interface the mean density of the segment between the two particles.
#include "isph/core/sph.hpp"
#include <vector>

namespace isph {

class Ranks;

/// The soil fraction H(s) seen by a particle at signed distance s (> 0 inside) from a flat
/// interface, on the initial lattice of spacing dx with the interface between two rows: exact at
/// s = (m + 1/2) dx (the discrete kernel sums; the continuous half-space integral differs from them
/// by 2 % at h = dx, which would misplace the interface by a tenth of dx), linear in between, 0 and
/// 1 beyond the support. Its inverse turns a measured fraction back into a distance.
class HalfSpaceFraction {
public:
  HalfSpaceFraction(const Kernel& kernel, double dx);
  double operator()(double s) const;
  /// The distance s with H(s) = c.
  double inverse(double c) const;

private:
  double dx_;
  double offset_;                ///< s / dx + offset_ is the table position
  std::vector<double> fraction_; ///< H at s = (m - offset_) dx
};

/// Per fluid particle (indexed like the particle store; walls hold 0): what the particle sees of
/// the interface between its material and the other fluid material.
template <int D>
struct MaterialInterface {
  bool present = false;              ///< fluid particles of two rest densities exist
  std::vector<double> soil_fraction; ///< c_i = sum_soil V_j W_ij / sum_j V_j W_ij (Eq. 22)
  std::vector<double> distance;      ///< signed distance to the interface, > 0 in the soil [m]
  std::vector<Vec<D>> normal;        ///< unit normal into the soil (0 where the support is pure)
  double water_density = 0.0;        ///< rest densities of the two sides [kg/m^3]
  double soil_density = 0.0;

  /// The rest density on the side of signed distance phi.
  double density_at(double phi) const { return phi > 0.0 ? soil_density : water_density; }
};

/// Fills `out` from the current positions: c_i by Shepard's ratio over the neighbours (walls taking
/// the material next to them), the distance as H^{-1}(c_i) (exact on the lattice for a flat
/// interface), the normal along the gradient of the soil indicator. Over several ranks (`ranks`,
/// else null) the ghosts' values are their owners'.
template <int D>
void locate_interface(const SphContext<D>& c, const HalfSpaceFraction& H, MaterialInterface<D>& out,
                      const Ranks* ranks = nullptr);

} // namespace isph
