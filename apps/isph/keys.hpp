#pragma once
/// \file keys.hpp
/// The `isph keys` verb: every scalar scene key with its default, unit, bounds and description,
/// printed from the settings' declarations (isph::simulation_settings, scene::scene_settings).
#include <filesystem>
#include <string>
#include <vector>

namespace app {

struct KeysOptions {
  std::filesystem::path scene;        ///< given: its values beside the defaults
  std::vector<std::string> overrides; ///< --set key.path=value
  bool markdown = false;              ///< the README's key reference (a Markdown table)
};

/// The key reference as text (or Markdown).
std::string key_reference(const KeysOptions& opt);

/// Prints key_reference; returns an ExitCode.
int keys(const KeysOptions& opt);

} // namespace app
