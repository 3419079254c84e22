#include "scene.hpp"

namespace scene {

namespace {

using S = Scene;
using R = RenderBlock;

std::vector<isph::Setting<S>> make_table() {
  using isph::at_least;
  using isph::positive;
  using isph::setting;
  using isph::within;
  return {
      setting<S, &S::render, &R::enabled>(
          "render.enabled", "",
          "frames rendered while the run goes (true when the block is given)"),
      setting<S, &S::render, &R::width>("render.width", "px", "frame width", within(64, 8192)),
      setting<S, &S::render, &R::height>("render.height", "px", "frame height", within(64, 8192)),
      setting<S, &S::render, &R::surfaces>(
          "render.surfaces", "", "3D: the water and the soil as surfaces (false: spheres)"),
      setting<S, &S::render, &R::azimuth>("render.camera.azimuth", "deg",
                                          "3D camera's azimuth about the vertical"),
      setting<S, &S::render, &R::elevation>("render.camera.elevation", "deg",
                                            "3D camera's elevation above the horizontal"),
      setting<S, &S::render, &R::zoom>("render.camera.zoom", "",
                                       "magnification of the framed region", positive()),
      setting<S, &S::profiles, &ProfilesBlock::enabled>(
          "profiles.enabled", "",
          "free-surface and bed profiles along x in DIR/profiles (true when the block is given)"),
      setting<S, &S::profiles, &ProfilesBlock::bin>(
          "profiles.bin", "m", "bin width of the profiles along x", at_least(0, "0: dx")),
      setting<S, &S::checkpoint, &CheckpointBlock::every_steps>(
          "checkpoint.every_steps", "", "a checkpoint every this many steps",
          at_least(0, "0: off")),
      setting<S, &S::checkpoint, &CheckpointBlock::every_minutes>(
          "checkpoint.every_minutes", "min", "a checkpoint every this many minutes of wall time",
          at_least(0, "0: off")),
  };
}

} // namespace

const std::vector<isph::Setting<Scene>>& scene_settings() {
  static const std::vector<isph::Setting<Scene>> table = make_table();
  return table;
}

} // namespace scene
