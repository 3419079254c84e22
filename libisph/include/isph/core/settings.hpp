#pragma once
/// \file settings.hpp
/// Every scalar setting of a run (SimulationConfig), declared once with its scene key, unit,
/// description and bounds (setting.hpp). The scene reader fills the config by walking this
/// table, `isph::validate` checks its bounds, and `isph keys` and the README's key reference are
/// printed from it.
#include "isph/core/config.hpp"
#include "isph/core/setting.hpp"
#include <vector>

namespace isph {

/// The table, in the order of the README's key reference.
const std::vector<Setting<SimulationConfig>>& simulation_settings();

} // namespace isph
