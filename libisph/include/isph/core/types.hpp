#pragma once
/// \file types.hpp
/// Basic types shared by every part of the solver: fixed-size vectors for 2D and 3D, phases.
#include <Eigen/Core>
#include <Eigen/LU>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace isph {

/// A position, velocity or force in D dimensions (D = 2 or 3).
template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

/// A D x D tensor (velocity gradient, strain rate, stress).
template <int D>
using Mat = Eigen::Matrix<double, D, D>;

/// What a particle is. The numeric values are written to the output files (dataset `phase`).
/// Soil is the flowing (Bingham or Newtonian) soil; ElasticSoil the elastic soil, which for the
/// water is a moving boundary like a wall.
enum class Phase : std::uint8_t { Water = 0, Wall = 1, Soil = 2, Structure = 3, ElasticSoil = 4 };

/// Why the pressure projection holds a particle's pressure at 0 (a Dirichlet condition) instead
/// of solving for it. Each state has one writer.
enum class PressureCondition : std::uint8_t {
  Solved = 0,      ///< an unknown of the PPE
  FreeSurface = 1, ///< fluid on the free surface: kernel sum below pressure.surface_threshold
  NarrowGap = 2,   ///< fluid in a gap under one particle layer beside a free body, held as the
                   ///< free surface is (Simulation::density_and_free_surface, docs/method.md)
  Island = 3,      ///< the fluid particle that pins water cut off from every free surface at 0
                   ///< (PressurePoisson, the closed domain's mean)
  DryWall = 4,     ///< a wall above the water line: it can push the water but not pull it (the
                   ///< PPE's active set)
};

/// True where the fluid's pressure is the atmosphere's: the free surface, and a narrow gap held
/// as it is.
inline bool at_free_surface(PressureCondition c) {
  return c == PressureCondition::FreeSurface || c == PressureCondition::NarrowGap;
}

/// True for the phases whose velocity is solved for (not fixed boundaries).
inline bool is_fluid(Phase p) {
  return p == Phase::Water || p == Phase::Soil;
}

/// Raised when a run cannot go on (NaN, particles escaping, PPE not converging). The run stops,
/// keeps its last good frame and reports `what()` as the diagnosis.
struct BlowUp : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Raised for a configuration that is impossible (negative density, dx larger than the domain...):
/// what() is "key: why"; key() names the scene key (dotted, as
/// "materials.soil.friction_angle"; empty when the error is not of one key), why() says what is
/// wrong, so that a scene reader can point at the key's line.
struct ConfigError : std::runtime_error {
  explicit ConfigError(const std::string& what) : std::runtime_error(what) {}
  ConfigError(std::string key, std::string why)
      : std::runtime_error(key + ": " + why), key_(std::move(key)), why_(std::move(why)) {}
  const std::string& key() const { return key_; }
  const std::string& why() const { return why_; }

private:
  std::string key_, why_;
};

} // namespace isph
