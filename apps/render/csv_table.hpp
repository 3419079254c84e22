#pragma once
/// \file csv_table.hpp
/// The CSVs that runs and tests write, read by column, for `isph report` and the probes' plots of
/// `isph render`. Each begins with its header; a run's units are in its run.json, what a test's
/// validation result holds in FILE.about beside it.
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace render {

/// A CSV with a header row: the columns by name, and what it holds.
struct Table {
  std::string file;
  std::string comment;                      ///< what FILE.about beside it says (its first line)
  std::map<std::string, std::string> units; ///< each column's SI unit (read_units())
  std::vector<std::string> names;           ///< the columns in the file's order
  std::map<std::string, std::vector<std::string>> column;
  /// The cells of column `name`; std::runtime_error naming the file when it has none.
  const std::vector<std::string>& text(const std::string& name) const {
    const auto it = column.find(name);
    if (it == column.end())
      throw std::runtime_error(
          fmt::format("{}: no column '{}' (a CSV of another layout?)", file, name));
    return it->second;
  }
  /// The SI unit of column `name`; empty when none is known.
  std::string unit(const std::string& name) const {
    const auto it = units.find(name);
    return it == units.end() ? std::string() : it->second;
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

/// Reads `file` into t, and `file`.about into t.comment where there is one; false when the CSV
/// cannot be opened or has no header row.
bool read_table(const std::filesystem::path& file, Table& t);

/// Reads the units of the run's CSV `csv` (its path in the run's folder, "probes.csv") from
/// RUN_DIR/run.json into t.units; false, leaving them empty, when run.json is missing, unreadable
/// or does not describe `csv`.
bool read_units(const std::filesystem::path& run_dir, const std::string& csv, Table& t);

} // namespace render
