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

/// Nearest-rank percentile of a non-empty list (p in (0, 100]).
inline double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
  return v[std::max<std::size_t>(rank, 1) - 1];
}

/// The median (or the 90th percentile) with `digits` decimals, "-" for an empty list.
inline std::string Stat(const std::vector<double>& v, bool median, int digits) {
  if (v.empty()) return "-";
  return fmt::format("{:.{}f}", median ? Median(v) : Percentile(v, 90.0), digits);
}

/// part / whole as a percentage with one decimal, "-" for an empty whole.
inline std::string Percent(int part, int whole) {
  return whole == 0 ? "-" : fmt::format("{:.1f}", 100.0 * part / whole);
}

}  // namespace centibug::bench::internal
