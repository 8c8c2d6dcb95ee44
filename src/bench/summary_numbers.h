// Numbers of summary.md (internal): runs.csv cells read back, medians and percentages, shared
// by its sections.
#pragma once

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace centibug::bench::internal {

/// A whole cell as a finite number; nullopt for an empty or non-numeric cell.
inline std::optional<double> ParseNumber(const std::string& text) {
  if (text.empty()) return std::nullopt;
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

/// Median of a non-empty list.
inline double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// part / whole as a percentage with one decimal, "-" for an empty whole.
inline std::string Percent(int part, int whole) {
  return whole == 0 ? "-" : fmt::format("{:.1f}", 100.0 * part / whole);
}

}  // namespace centibug::bench::internal
