// The crowd section of summary.md (internal): when a suite ran the calibration planner
// `still`, each case where `still` was hit standing where it started is "unavoidable at
// rest" (replayed pedestrians do not react), and every planner's results are given over all
// cases and over the others. docs/benchmarks.md, "Crowds".
#pragma once

#include <string>

#include "centibug/bench.h"

namespace centibug::bench::internal {

/// The markdown section, or "" when the table has no `still` runs.
std::string CrowdSection(const RunTable& table);

}  // namespace centibug::bench::internal
