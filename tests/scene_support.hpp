#pragma once
/// \file scene_support.hpp
/// The simulation of a scene of assets/scenes (the scene reader's), for the tests of the shipped
/// scenes; the physics tests build their cases with libisph (support.hpp).
#include "scene.hpp"
#include "support.hpp"

namespace testing_support {

/// A simulation of a parsed scene, seeded.
template <int D>
std::unique_ptr<isph::Simulation<D>> simulation_of(scene::Scene sc) {
  auto p = scene::seed_particles<D>(sc);
  return std::make_unique<isph::Simulation<D>>(sc.config, std::move(p));
}

/// A simulation of the scene file `name` of assets/scenes, with `--set` style overrides.
template <int D>
std::unique_ptr<isph::Simulation<D>> scene_simulation(const std::string& name,
                                                      const std::vector<std::string>& overrides) {
  return simulation_of<D>(scene::load_scene(std::string(ISPH_SCENES_DIR) + "/" + name, overrides));
}

} // namespace testing_support
