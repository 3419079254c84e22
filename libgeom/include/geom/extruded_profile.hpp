#pragma once
/// \file extruded_profile.hpp
/// The solid under a bed profile (a beach, a bathymetry section): a polygon extruded across.
#include "geom/mesh.hpp"
#include <array>
#include <vector>

namespace geom {

/// A point of a profile: its coordinate along the profile and its elevation.
using ProfilePoint = std::array<double, 2>;

/// The closed, outward-oriented solid bounded above by the polyline `profile` (coordinates s
/// strictly increasing, elevations u above `base`), below by u = base and at its two ends by
/// vertical faces, in the plane of axes `along` (s) and `up` (u), extruded over [lo, hi] along
/// the third axis. Throws MeshError when the profile has under two points, its s does not
/// increase, a point is not above the base, the axes are not two different ones of 0-2, or
/// lo >= hi.
TriangleMesh extruded_profile(const std::vector<ProfilePoint>& profile, double base, int along,
                              int up, double lo, double hi);

} // namespace geom
