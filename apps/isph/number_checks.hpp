#pragma once
/// \file number_checks.hpp
/// Checks of the command line's numbers whose messages name the bound in words (CLI11's own
/// ranges print the largest double written out in full).
#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <string>

namespace app {

/// A whole number of at least `least` (--threads).
inline CLI::Validator whole_number_at_least(long least) {
  return CLI::Validator(
      [least](std::string& text) -> std::string {
        long value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (error == std::errc() && stop == end && value >= least) return {};
        return fmt::format("must be a whole number of at least {}, not '{}'", least, text);
      },
      fmt::format("INT>={}", least));
}

/// A number above zero, in `unit` (--end-time, --dx).
inline CLI::Validator number_above_zero(const std::string& unit) {
  return CLI::Validator(
      [unit](std::string& text) -> std::string {
        char* stop = nullptr;
        const double value = std::strtod(text.c_str(), &stop);
        if (!text.empty() && *stop == '\0' && std::isfinite(value) && value > 0.0) return {};
        return fmt::format("must be a number above zero [{}], not '{}'", unit, text);
      },
      fmt::format("NUMBER>0 [{}]", unit));
}

} // namespace app
