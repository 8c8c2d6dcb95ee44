// `centibug bench --traces DIR`: one run's trace.csv and result.json, written exactly as
// `centibug run --out` writes them, so that outside tools (tests/judge/body_judge.py) can
// judge every run of a suite (internal to centibug_bench).
#pragma once

#include <cstdint>
#include <string>

#include "centibug/metrics.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"

namespace centibug::bench::internal {

/// `case_scenario` as the run saw it: the planner entry's type and resolved parameters, the
/// run's seed and time limit (what the --dump file of the run says).
ScenarioDef RunScenario(const ScenarioDef& case_scenario, const std::string& planner_type,
                        const PlannerParams& resolved_params, std::uint64_t seed,
                        double max_time_s);

/// Writes `folder`/trace.csv and `folder`/result.json (the folder is created) with the
/// writers `centibug run` uses; `metrics` must come from ComputeMetrics on `trace`, and its
/// planner and seed are replaced by the run's. Throws std::runtime_error naming the file.
void WriteRunTraces(const std::string& folder, const ScenarioDef& run_scenario,
                    const Trace& trace, const Metrics& metrics);

}  // namespace centibug::bench::internal
