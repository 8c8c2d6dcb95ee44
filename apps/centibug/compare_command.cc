// `centibug compare SCENARIO --planners a,b,c --out DIR`: runs every planner on the same
// scenario (same robot, sensor, seed) and overlays their head paths in one SVG (the MCSB
// paper's Figure 1), with the optimal reference path dashed.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "centibug/errors.h"
#include "centibug/metrics.h"
#include "centibug/output.h"
#include "centibug/planner.h"
#include "centibug/reference.h"
#include "centibug/scenario.h"
#include "commands.h"

namespace centibug::cli {
namespace {

struct CompareOptions {
  std::string scenario_path;          ///< empty: the built-in default scenario
  std::vector<std::string> planners;  ///< empty: every registered planner
  std::string out_dir = "out/compare";
  std::string data_dir;
};

int Execute(const CompareOptions& options) {
  ScenarioDef scenario;
  World world;
  std::vector<const PlannerInfo*> planners;
  try {
    if (options.out_dir.empty())
      throw InputError("<command line>", 0, "--out", "must not be empty");
    if (options.scenario_path.empty()) {
      scenario = DefaultScenario();
    } else {
      LoadOptions load_options;
      load_options.data_dir = ResolveDataDir(options.data_dir);
      scenario = LoadScenario(options.scenario_path, load_options);
    }
    world = BuildWorld(scenario);
    if (options.planners.empty()) {
      for (const PlannerInfo& info : PlannerRegistry()) {
        if (!info.calibration) planners.push_back(&info);  // the baselines only when named
      }
    }
    for (const std::string& name : options.planners) {
      const PlannerInfo* info = FindPlanner(name);
      if (info == nullptr) {
        throw InputError("<command line>", 0, "--planners",
                         "unknown planner '" + name + "' (see `centibug list`)");
      }
      planners.push_back(info);
    }
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }

  std::vector<Trace> traces;
  std::vector<ComparedRun> runs;
  traces.reserve(planners.size());
  ReferencePath reference;
  try {
    reference = OptimalPath(scenario);
    for (const PlannerInfo* info : planners) {
      ScenarioDef variant = scenario;
      if (variant.planner.type != info->name) {
        // The scenario's parameters belong to its own planner; the others use their defaults.
        variant.planner.type = info->name;
        variant.planner.params = ResolveParams(*info, {});
      }
      variant.sim.scan_record_every = 0;  // the picture needs poses only
      traces.push_back(RunScenario(variant, world));
      runs.push_back({info->name, &traces.back(), ComputeMetrics(variant, traces.back())});
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }

  const std::filesystem::path out(options.out_dir);
  const std::filesystem::path svg_path = out / "compare.svg";
  try {
    std::filesystem::create_directories(out);
    WriteFileAtomically(
        svg_path.string(),
        CompareSvg(scenario, world, runs, reference.found ? reference.points : std::vector<Vec2>{},
                   reference.found ? reference.length_m : 0.0));
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: writing {}: {}\n", svg_path.string(), e.what());
    return kExitBadInput;
  }

  fmt::print("scenario: {} [{}]\n", scenario.name, scenario.source);
  if (reference.found) {
    fmt::print("optimal:  {:.3f} m ({}, r = disc radius)\n", reference.length_m, reference.method);
  } else {
    fmt::print("optimal:  none ({})\n", reference.reason);
  }
  fmt::print("{:<12} {:<12} {:>9} {:>7} {:>9} {:>10}\n", "planner", "outcome", "path m", "ratio",
             "TC s", "collisions");
  for (const ComparedRun& run : runs) {
    const Metrics& m = run.metrics;
    const std::string ratio = reference.found && m.outcome == "reached"
                                  ? fmt::format("{:.3f}", m.head_path_length_m / reference.length_m)
                                  : "-";
    fmt::print("{:<12} {:<12} {:>9.3f} {:>7} {:>9.1f} {:>10}\n", run.label, m.outcome,
               m.head_path_length_m, ratio, m.time_cost_tc_s, m.collisions);
  }
  fmt::print("wrote:    {}\n", svg_path.string());
  return kExitOk;
}

}  // namespace

void AddCompareCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* compare = app.add_subcommand(
      "compare", "Run several planners on one scenario and overlay their paths in compare.svg");
  compare->footer(
      "Every planner gets the same robot, sensor, seed and world. Planners other than the\n"
      "scenario's own run with their default parameters. The dashed red line is the optimal\n"
      "reference (full knowledge of the static world, a disc of the head's radius r).\n"
      "Exit codes: 0 = picture written (whatever the outcomes), 1 = bad input or I/O error.\n"
      "Example:\n"
      "  centibug compare scenarios/u_trap.yaml --planners mcsb,bug2,tangentbug --out out/cmp");
  compare->add_option("scenario", options->scenario_path,
                      "Scenario YAML file (default: the built-in default scenario)");
  compare
      ->add_option("--planners", options->planners,
                   "Comma-separated planner names (default: every registered planner)")
      ->delimiter(',');
  compare->add_option("--out", options->out_dir, "Output folder, created if needed")
      ->capture_default_str();
  compare->add_option("--data-dir", options->data_dir, kDataDirHelp);
  compare->callback([options, exit_code]() { *exit_code = Execute(*options); });
}

}  // namespace centibug::cli
