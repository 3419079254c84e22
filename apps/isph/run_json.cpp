#include "run_json.hpp"
#include "isph/version.hpp"
#include <fmt/format.h>
#include <stdexcept>

namespace app {

namespace {

/// `text` as a JSON string (quotes, backslashes and control characters escaped).
std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\')
      out += {'\\', c};
    else if (static_cast<unsigned char>(c) < 0x20)
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
    else
      out += c;
  }
  return out + "\"";
}

} // namespace

std::string run_json(const std::string& scene, const std::vector<CsvDescription>& csvs) {
  std::string out =
      fmt::format("{{\n  \"isph_version\": {},\n  \"isph_revision\": {},\n"
                  "  \"scene\": {},\n  \"csv\": {{",
                  json_string(isph::version()), json_string(isph::revision()), json_string(scene));
  for (std::size_t k = 0; k < csvs.size(); ++k) {
    const auto& c = csvs[k];
    if (c.columns.size() != c.units.size())
      throw std::logic_error(
          fmt::format("{}: {} columns but {} units", c.file, c.columns.size(), c.units.size()));
    out += fmt::format("{}\n    {}: {{\n      \"about\": {},\n      \"units\": {{", k ? "," : "",
                       json_string(c.file), json_string(c.about));
    for (std::size_t i = 0; i < c.columns.size(); ++i)
      out += fmt::format("{}{}: {}", i ? ", " : "", json_string(c.columns[i]),
                         json_string(c.units[i]));
    out += "}\n    }";
  }
  return out + (csvs.empty() ? "}\n}\n" : "\n  }\n}\n");
}

} // namespace app
