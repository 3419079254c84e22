/// \file scene_fuzz.cpp
/// libFuzzer target: any text given to the scene parser either reads as a scene or is refused with
/// a SceneError; anything else (another exception, a crash, a sanitizer report, a hang) is a
/// finding. Seeds: assets/scenes.
#include "scene.hpp"
#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    scene::parse_scene(text, "fuzz.yaml");
  } catch (const scene::SceneError&) {
  }
  return 0;
}
