#include "csv_table.hpp"
#include <fstream>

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
  std::string line;
  std::vector<std::string>& names = t.names;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      const auto text = line.find_first_not_of("# ");
      if (text == std::string::npos) continue;
      if (line.compare(text, 5, "isph ") == 0 && t.written_by.empty() && t.comment.empty()) {
        t.written_by = line.substr(text);
        continue;
      }
      if (line.compare(text, 6, "units:") == 0) {
        t.units = split(line.substr(line.find_first_not_of(' ', text + 6)), ',');
        continue;
      }
      if (!t.comment.empty()) t.comment.push_back(' ');
      t.comment.append(line, text);
      continue;
    }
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

} // namespace render
