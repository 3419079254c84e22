#include "csv_table.hpp"
#include <fstream>
#include <yaml-cpp/yaml.h>

namespace render {

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> out{""};
  for (char c : line) {
    if (c == separator)
      out.emplace_back();
    else
      out.back().push_back(c);
  }
  return out;
}

bool read_table(const std::filesystem::path& file, Table& t) {
  std::ifstream in(file);
  if (!in) return false;
  t.file = file.string();
  std::ifstream about(file.string() + ".about");
  std::getline(about, t.comment);
  std::string line;
  std::vector<std::string>& names = t.names;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = split(line, ',');
    if (names.empty()) {
      names = cells;
      continue;
    }
    for (std::size_t k = 0; k < names.size(); ++k)
      t.column[names[k]].push_back(k < cells.size() ? cells[k] : "");
  }
  return !names.empty();
}

bool read_units(const std::filesystem::path& run_dir, const std::string& csv, Table& t) {
  t.units.clear();
  try { // run.json is JSON, which YAML reads
    const YAML::Node units = YAML::LoadFile((run_dir / "run.json").string())["csv"][csv]["units"];
    if (!units.IsMap()) return false;
    for (const auto& u : units)
      t.units[u.first.as<std::string>()] = u.second.as<std::string>();
  } catch (const YAML::Exception&) {
    t.units.clear();
    return false;
  }
  return true;
}

} // namespace render
