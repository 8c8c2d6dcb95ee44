// trace.csv and result.json of one bench run (see run_traces.h).
#include "bench/run_traces.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "centibug/output.h"

namespace centibug::bench::internal {

namespace fs = std::filesystem;

ScenarioDef RunScenario(const ScenarioDef& case_scenario, const std::string& planner_type,
                        const PlannerParams& resolved_params, std::uint64_t seed,
                        double max_time_s) {
  ScenarioDef scenario = case_scenario;
  scenario.planner.type = planner_type;
  scenario.planner.params = resolved_params;
  scenario.sim.seed = seed;
  scenario.sim.max_time = max_time_s;
  scenario.sim.scan_record_every = 0;
  return scenario;
}

void WriteRunTraces(const std::string& folder, const ScenarioDef& run_scenario,
                    const Trace& trace, const Metrics& metrics) {
  Metrics run_metrics = metrics;
  run_metrics.planner = run_scenario.planner.type;
  run_metrics.seed = run_scenario.sim.seed;
  // Rendered before anything touches the disk.
  const std::string result = ResultJson(run_scenario, run_metrics);
  const std::string csv = TraceCsv(trace);
  std::error_code error;
  fs::create_directories(folder, error);
  if (error || !fs::is_directory(folder)) {
    throw std::runtime_error("cannot create " + folder +
                             (error ? ": " + error.message() : std::string()));
  }
  WriteFileAtomically((fs::path(folder) / "trace.csv").string(), csv);
  WriteFileAtomically((fs::path(folder) / "result.json").string(), result);
}

}  // namespace centibug::bench::internal
