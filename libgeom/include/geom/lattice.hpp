#pragma once
/// \file lattice.hpp
/// The global particle lattice: every region of a scene is seeded on the same lattice (nodes at
/// (k + 1/2) dx along each axis), so that neighbouring regions tile with neither gaps nor overlaps.
#include <array>
#include <cstdint>
#include <unordered_set>
#include <utility>
#include <vector>

namespace geom {

using Point = std::array<double, 3>;

/// An axis-aligned box [lo, hi); in 2D the third coordinate is ignored.
struct Box {
  Point lo{0, 0, 0};
  Point hi{0, 0, 0};
};

/// Indices [first, last] of the lattice nodes (k + 1/2) dx with lo <= (k + 1/2) dx < hi along one
/// axis (a small tolerance makes bounds on multiples of dx exact); empty when last < first.
std::pair<long, long> node_range(double lo, double hi, double dx);

/// Lattice nodes of spacing dx inside the box (lo <= x < hi on each of the first `dim` axes).
std::vector<Point> lattice_fill(const Box& box, double dx, int dim);

/// The side of a box left open: axis `axis` (-1: none) at its high end (`high`) or its low end.
struct OpenSide {
  int axis = -1;
  bool high = true;
};

/// The walls of a container whose inside is `inner`: `layers` lattice layers thick on every side
/// but the open one.
std::vector<Point> container_walls(const Box& inner, double dx, int layers, int dim,
                                   OpenSide open = {});

/// Remembers which lattice nodes a region has taken, so that a later region never duplicates a
/// particle of an earlier one (region priority is the order of claiming).
class LatticeOccupancy {
public:
  LatticeOccupancy(double dx, int dim) : dx_(dx), dim_(dim) {}
  /// True (and the node is marked taken) when no earlier region took the node of p.
  bool claim(const Point& p);
  /// Room for `n` more nodes without rehashing.
  void reserve(std::size_t n) { taken_.reserve(taken_.size() + n); }

private:
  double dx_;
  int dim_;
  std::unordered_set<std::uint64_t> taken_;
};

} // namespace geom
