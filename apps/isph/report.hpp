#pragma once
/// \file report.hpp
/// The `isph report` verb: the validation report (OUT/validation.md and its plots in
/// OUT/validation/) from the CSVs the validation tests write (`ctest -L validation` and the
/// default suite write them to build/tests/validation-results/).
#include <filesystem>

namespace report {

struct ReportOptions {
  std::filesystem::path results;      ///< the directory of the validation tests' CSVs
  std::filesystem::path out = "docs"; ///< validation.md and validation/*.png go here
};

/// Writes the report for every case whose CSVs are in `results` (each simulated curve drawn
/// against its reference, with the error) and lists the cases it found no CSV for. Returns a
/// process exit code (0; 2 when `results` holds none of the expected files).
int validation_report(const ReportOptions& opt);

} // namespace report
