#pragma once
/// \file scene_support.hpp
/// The simulation of a scene of assets/scenes (the scene reader's), for the tests of the shipped
/// scenes; the physics tests build their cases with libisph (support.hpp).
#include "isph/io/probes.hpp"
#include "scene.hpp"
#include "support.hpp"
#include <algorithm>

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

/// The probes of a scene of assets/scenes read at t = 0 and at the first step at or after each
/// probes.interval, to `end` (the scene's time.end when negative).
struct ProbeRecord {
  isph::ProbeSettings probes;     ///< the scene's probes, as read
  std::vector<std::string> names; ///< the columns (isph::Probes::columns)
  std::vector<double> t;
  std::vector<std::vector<double>> values; ///< per column
  const std::vector<double>& column(const std::string& name) const {
    return values.at(
        static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin()));
  }
};

template <int D>
ProbeRecord record_probes(const std::string& name, const std::vector<std::string>& overrides,
                          double end = -1.0) {
  const scene::Scene sc = scene::load_scene(std::string(ISPH_SCENES_DIR) + "/" + name, overrides);
  auto sim = simulation_of<D>(sc);
  const isph::Probes<D> probes(sc.probes, sim->config());
  ProbeRecord r;
  r.probes = sc.probes;
  r.names = probes.columns();
  r.values.resize(r.names.size());
  double next = 0.0;
  const auto read = [&] {
    if (sim->time() < next * (1 - 1e-12)) return;
    next = sim->time() + sc.probes.interval;
    r.t.push_back(sim->time());
    const std::vector<double> v = probes.measure(sim->context());
    for (std::size_t k = 0; k < v.size(); ++k)
      r.values[k].push_back(v[k]);
  };
  read();
  run_until(*sim, end < 0 ? sc.config.time.end : end, [&](const isph::StepStats&) { read(); });
  return r;
}

} // namespace testing_support
