#include "keys.hpp"
#include "run.hpp"
#include "scene.hpp"
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <optional>

namespace app {

namespace {

/// One row of the reference: the key, its value in the scene (when given), its default, unit,
/// bounds (or words) and description.
struct Row {
  std::string key, value, fallback, unit, bounds, about;
};

template <class Root>
void add_rows(std::vector<Row>& rows, const std::vector<isph::Setting<Root>>& table,
              const Root* given) {
  const Root defaults{};
  for (const auto& s : table) {
    Row r{std::string(s.key),
          given ? s.text(*given) : "",
          s.required ? std::string("required") : s.text(defaults),
          std::string(s.unit),
          s.type == isph::SettingType::Word   ? fmt::format("{}", fmt::join(s.words(), " | "))
          : s.type == isph::SettingType::Flag ? "true | false"
                                              : s.bounds.interval(),
          std::string(s.about)};
    if (!s.bounds.why.empty()) r.bounds += fmt::format(" ({})", s.bounds.why);
    rows.push_back(std::move(r));
  }
}

std::string markdown(const std::vector<Row>& rows) {
  // A '|' inside a cell would end it ("max|v|", the words' separators): escaped.
  const auto cell = [](std::string t) {
    for (std::size_t at = t.find('|'); at != std::string::npos; at = t.find('|', at + 2))
      t.replace(at, 1, "\\|");
    return t;
  };
  std::string out = "| key | default | unit | values | what it is |\n|---|---|---|---|---|\n";
  for (const auto& r : rows)
    out += fmt::format("| `{}` | {} | {} | {} | {} |\n", r.key, r.fallback, r.unit, cell(r.bounds),
                       cell(r.about));
  return out;
}

std::string text(const std::vector<Row>& rows, bool with_values) {
  std::size_t wide = 0;
  for (const auto& r : rows)
    wide = std::max(wide, r.key.size());
  std::string out;
  for (const auto& r : rows) {
    out += fmt::format("{:<{}}  ", r.key, wide);
    if (with_values) out += fmt::format("{:<12} ", r.value);
    out += fmt::format("(default {}{}{})  {}\n", r.fallback, r.unit.empty() ? "" : " ", r.unit,
                       r.about);
    if (!r.bounds.empty()) out += fmt::format("{:<{}}  values: {}\n", "", wide, r.bounds);
  }
  return out;
}

} // namespace

std::string key_reference(const KeysOptions& opt) {
  std::optional<scene::Scene> given;
  if (!opt.scene.empty()) given = scene::load_scene(opt.scene, opt.overrides);
  std::vector<Row> rows;
  add_rows(rows, isph::simulation_settings(), given ? &given->config : nullptr);
  add_rows(rows, scene::scene_settings(), given ? &*given : nullptr);
  add_rows(rows, isph::probe_settings(), given ? &given->probes : nullptr);
  return opt.markdown ? markdown(rows) : text(rows, given.has_value());
}

int keys(const KeysOptions& opt) {
  try {
    fmt::print("{}", key_reference(opt));
    return Ok;
  } catch (const scene::SceneError& e) {
    fmt::print(stderr, "isph keys: {}\n", e.what());
    return InputError;
  }
}

} // namespace app
