#pragma once
/// \file run_json.hpp
/// DIR/run.json: what wrote a run (isph's version and git revision, the scene) and what each of
/// its CSVs holds (a note, each column's SI unit). It keeps these out of the CSVs, whose first line
/// is their header, so that pandas, numpy.genfromtxt, gnuplot and spreadsheets read them as they
/// are.
#include <string>
#include <vector>

namespace app {

/// One CSV of a run: its path in the run's folder, what it holds, and its columns in order with
/// their SI units ("" for a count or a dimensionless number).
struct CsvDescription {
  std::string file;
  std::string about;
  std::vector<std::string> columns, units;
};

/// run.json's text for a run of the scene file `scene`, describing `csvs`:
/// {"isph_version", "isph_revision", "scene", "csv": {FILE: {"about", "units": {COLUMN: UNIT}}}}.
std::string run_json(const std::string& scene, const std::vector<CsvDescription>& csvs);

} // namespace app
