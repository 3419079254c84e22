#pragma once
/// \file csv_table.hpp
/// The CSVs that runs and tests write (a header row after any '#' lines), read by column, for
/// `isph report` and the probes' plots of `isph render`.
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace render {

/// A CSV with a header row after any '#' lines: the '#' lines and the columns by name.
struct Table {
  std::string file;
  std::string written_by; ///< "isph VERSION (REVISION)" from the first line of the project's logs
  std::string comment;    ///< the other '#' lines, joined
  std::vector<std::string> units; ///< a "# units: A,B,..." line: each column's SI unit, in order
  std::vector<std::string> names; ///< the columns in the file's order
  std::map<std::string, std::vector<std::string>> column;
  /// The cells of column `name`; std::runtime_error naming the file when it has none.
  const std::vector<std::string>& text(const std::string& name) const {
    const auto it = column.find(name);
    if (it == column.end())
      throw std::runtime_error(
          fmt::format("{}: no column '{}' (a CSV of another layout?)", file, name));
    return it->second;
  }
  /// The SI unit of column `name` from the units line; empty without one.
  std::string unit(const std::string& name) const {
    for (std::size_t k = 0; k < names.size() && k < units.size(); ++k)
      if (names[k] == name) return units[k];
    return {};
  }
  std::vector<double> numbers(const std::string& name) const {
    std::vector<double> out;
    for (const auto& s : text(name)) {
      try {
        out.push_back(s.empty() ? NAN : std::stod(s));
      } catch (const std::logic_error&) {
        throw std::runtime_error(
            fmt::format("{}: column '{}': '{}' is not a number", file, name, s));
      }
    }
    return out;
  }
};

/// The fields of `line` between separators (one empty field for an empty line).
std::vector<std::string> split(const std::string& line, char separator);

/// Reads `file` into t; false when it cannot be opened or has no header row.
bool read_table(const std::filesystem::path& file, Table& t);

} // namespace render
