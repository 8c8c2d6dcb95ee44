// `centibug run`: load (or take the built-in) scenario, apply overrides, simulate, write the
// outputs and print a short summary.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "centibug/errors.h"
#include "centibug/metrics.h"
#include "centibug/output.h"
#include "centibug/planner.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"
#include "centibug/world.h"
#include "commands.h"

namespace centibug::cli {
namespace {

struct RunOptions {
  std::string scenario_path;  ///< empty: the built-in default scenario
  std::string planner;        ///< empty: the scenario's planner
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::string out_dir = "out";
  std::string data_dir;
  bool quiet = false;
  std::uint64_t trace_stride = 1;
};

/// Accepts only decimal digits that fit in 64 bits: CLI11 would otherwise let "-3" wrap
/// around to 2^64 - 3.
CLI::Validator Uint64Validator() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (text.empty() || ec != std::errc() || ptr != end) {
          return "must be an integer in [0, 18446744073709551615], got '" + text + "'";
        }
        return "";
      },
      "");
}

std::vector<std::string> PlannerNames() {
  std::vector<std::string> names;
  for (const PlannerInfo& info : PlannerRegistry()) names.push_back(info.name);
  return names;
}

/// Loads the scenario and applies the command-line overrides. Throws InputError or
/// std::invalid_argument on bad input.
ScenarioDef PrepareScenario(const RunOptions& options) {
  ScenarioDef scenario;
  if (options.scenario_path.empty()) {
    scenario = DefaultScenario();
  } else {
    LoadOptions load_options;
    load_options.data_dir = ResolveDataDir(options.data_dir);
    scenario = LoadScenario(options.scenario_path, load_options);
  }
  if (!options.planner.empty() && options.planner != scenario.planner.type) {
    const PlannerInfo* info = FindPlanner(options.planner);
    if (info == nullptr) {
      throw InputError("<command line>", 0, "--planner",
                       "unknown planner '" + options.planner + "'");
    }
    // The scenario's parameters were resolved for a different planner, so the new one
    // starts from its own declared defaults.
    scenario.planner.type = info->name;
    scenario.planner.params = ResolveParams(*info, {});
  }
  if (options.seed_given) scenario.sim.seed = options.seed;
  return scenario;
}

void PrintSummary(const ScenarioDef& scenario, const Metrics& metrics,
                  const std::vector<std::string>& written) {
  const std::string outcome =
      metrics.reason.empty() ? metrics.outcome : metrics.outcome + " (" + metrics.reason + ")";
  fmt::print("scenario:       {} [{}]\n", scenario.name, scenario.source);
  fmt::print("planner:        {} (seed {})\n", metrics.planner, metrics.seed);
  fmt::print("outcome:        {}\n", outcome);
  fmt::print("sim time:       {:.3f} s\n", metrics.sim_time_s);
  fmt::print("time cost TC:   {:.3f} s\n", metrics.time_cost_tc_s);
  fmt::print("head path:      {:.3f} m\n", metrics.head_path_length_m);
  if (metrics.clearance_capped) {
    fmt::print("min clearance:  none within {:g} m\n", kClearanceCap);
  } else {
    fmt::print("min clearance:  {:.4f} m\n", metrics.min_clearance_m);
  }
  if (metrics.collisions == 0) {
    fmt::print("collisions:     0\n");
  } else {
    fmt::print("collisions:     {} (head {}, body {}, tail {}; self {}; {} with the head not "
               "driving)\n",
               metrics.collisions, metrics.collisions_head, metrics.collisions_body,
               metrics.collisions_tail, metrics.collisions_self, metrics.collisions_at_rest);
  }
  if (!metrics.moving_clearance_capped) {
    fmt::print("moving:         closest {:.4f} m, within {:g} m {:.1f}% of the time, {:.2f} s "
               "standing while one came closer\n",
               metrics.min_clearance_moving_m, kDiscomfortDistance, 100.0 * metrics.discomfort,
               metrics.still_while_approached_s);
  }
  fmt::print("steps:          {}\n", metrics.steps);
  fmt::print("planner time:   {:.1f} us/step\n", metrics.planner_us_per_step);
  for (std::size_t i = 0; i < written.size(); ++i) {
    fmt::print("{}{}\n", i == 0 ? "wrote:          " : "                ", written[i]);
  }
}

int Execute(const RunOptions& options) {
  // Everything that can fail on bad input happens before the first file is written.
  ScenarioDef scenario;
  World world;
  try {
    if (options.out_dir.empty())
      throw InputError("<command line>", 0, "--out", "must not be empty");
    scenario = PrepareScenario(options);
    world = BuildWorld(scenario);
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {  // ResolveParams
    fmt::print(stderr, "error: --planner {}: {}\n", options.planner, e.what());
    return kExitBadInput;
  }

  Trace trace;
  Metrics metrics;
  try {
    trace = RunScenario(scenario, world);
    metrics = ComputeMetrics(scenario, trace);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  try {
    OutputOptions output_options;
    output_options.trace_stride = static_cast<std::size_t>(options.trace_stride);
    WriteRunOutputs(options.out_dir, scenario, world, trace, metrics, output_options);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: writing {}: {}\n", options.out_dir, e.what());
    return kExitBadInput;
  }

  if (!options.quiet) {
    const std::filesystem::path out(options.out_dir);
    std::vector<std::string> written;
    for (const char* name : {"result.json", "trace.csv", "snapshots.svg", "player.html"}) {
      written.push_back((out / name).string());
    }
    PrintSummary(scenario, metrics, written);
  }
  return trace.outcome == Outcome::kReached ? kExitOk : kExitNotReached;
}

}  // namespace

void AddRunCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand(
      "run",
      "Simulate one scenario and write result.json, trace.csv, snapshots.svg and player.html");
  run->footer(
      "Exit codes: 0 = goal reached, 2 = finished without reaching it (unreachable, stuck,\n"
      "collision, timeout), 1 = bad input or I/O error (nothing is written).\n"
      "Examples:\n"
      "  centibug run --out out/default\n"
      "  centibug run --trace-stride 10 --out out/thin   # trace.csv with every 10th step\n"
      "  centibug run scenarios/open_field.yaml --planner mcsb --seed 7 --out out/open");
  run->add_option("scenario", options->scenario_path,
                  "Scenario YAML file (default: the built-in default scenario)");
  run->add_option("--planner", options->planner,
                  "Planner to use instead of the scenario's (its parameters reset to that "
                  "planner's defaults); see `centibug list`")
      ->check(CLI::IsMember(PlannerNames()));
  run->add_option("--seed", options->seed,
                  "Random seed overriding the scenario's sim.seed (sensor noise and anything "
                  "random)")
      ->check(Uint64Validator());
  run->add_option("--out", options->out_dir, "Output folder, created if needed")
      ->capture_default_str();
  run->add_option("--data-dir", options->data_dir, kDataDirHelp);
  run->add_option("--trace-stride", options->trace_stride,
                  "Write every N-th step to trace.csv, and the last one (1 = every step). "
                  "moved_m, turned_rad and collisions are then sums, min_clearance_m the "
                  "minimum, over the steps since the previous row; result.json, its "
                  "trace_hash and the pictures do not change")
      ->check(Uint64Validator())
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1'000'000'000}))
      ->capture_default_str();
  run->add_flag("--quiet,-q", options->quiet,
                "Print nothing on success (errors still go to stderr)");
  run->callback([run, options, exit_code]() {
    options->seed_given = run->count("--seed") > 0;
    *exit_code = Execute(*options);
  });
}

}  // namespace centibug::cli
