// `centibug bench SUITE.yaml`: every (scenario x planner x seed) of a suite on a thread pool,
// written to runs.csv, skipped.csv, summary.md and SVG plots; `--shard K/N` runs a 1/N
// slice, `--merge A.csv B.csv ... --out DIR` joins slices (docs/benchmarks.md).
#include <fmt/core.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "centibug/bench.h"
#include "centibug/errors.h"
#include "commands.h"

namespace centibug::cli {
namespace {

namespace fs = std::filesystem;

struct BenchOptions {
  std::string suite_path;
  std::string out_dir;
  int jobs = 0;  ///< 0: hardware threads
  std::string shard = "1/1";
  std::vector<std::string> merge;
  std::string dump_dir;
  std::string traces_dir;
  bool no_plots = false;
  std::string plot_script;
  std::string data_dir;
  bool quiet = false;
  bool dry_run = false;
};

void ParseShard(const std::string& text, int* k, int* n) {
  const std::size_t slash = text.find('/');
  auto number = [&](const std::string& part) {
    int value = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size()) return -1;
    return value;
  };
  if (slash != std::string::npos) {
    *k = number(text.substr(0, slash));
    *n = number(text.substr(slash + 1));
  }
  if (slash == std::string::npos || *n < 1 || *k < 1 || *k > *n) {
    throw InputError("<command line>", 0, "--shard",
                     "expected K/N with 1 <= K <= N (e.g. 2/8), got '" + text + "'");
  }
}

std::string ExecutableDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string(".") : exe.parent_path().string();
}

std::string FindPlotScript(const std::string& given) {
  if (!given.empty()) return given;
  const fs::path exe_dir(ExecutableDir());
  for (const fs::path& candidate :
       {exe_dir / ".." / "scripts" / "plot_bench.py", exe_dir / "scripts" / "plot_bench.py",
        exe_dir / ".." / "share" / "centibug" / "plot_bench.py",
        fs::path("scripts") / "plot_bench.py"}) {
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate.lexically_normal().string();
  }
  return "";
}

std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Runs scripts/plot_bench.py on out_dir/runs.csv if /usr/bin/python3 has matplotlib.
void MakePlots(const BenchOptions& options, const std::string& out_dir) {
  if (options.no_plots) return;
  const std::string python = "/usr/bin/python3";
  if (std::system((python + " -c 'import matplotlib' >/dev/null 2>&1").c_str()) != 0) {
    fmt::print(stderr,
               "note: no plots: {} with matplotlib is not available (install python3-matplotlib, "
               "or pass --no-plots)\n",
               python);
    return;
  }
  const std::string script = FindPlotScript(options.plot_script);
  if (script.empty()) {
    fmt::print(stderr, "note: no plots: scripts/plot_bench.py not found (give --plot-script)\n");
    return;
  }
  const std::string command = python + " " + ShellQuote(script) + " " +
                              ShellQuote((fs::path(out_dir) / "runs.csv").string()) + " " +
                              ShellQuote(out_dir) + (options.quiet ? " --quiet" : "");
  if (std::system(command.c_str()) != 0) {
    fmt::print(stderr, "warning: {} failed; runs.csv and summary.md are written\n", script);
  }
}

std::string Clock(double seconds) {
  const long total = static_cast<long>(seconds + 0.5);
  if (total >= 3600)
    return fmt::format("{}:{:02}:{:02}", total / 3600, total / 60 % 60, total % 60);
  return fmt::format("{}:{:02}", total / 60, total % 60);
}

// While a large suite loads (its generated worlds are built and validated one by one): a
// line every 5 s, so that nothing is silent for minutes.
bench::SuiteLoadProgress LoadProgress(bool quiet) {
  if (quiet) return nullptr;
  const auto start = std::chrono::steady_clock::now();
  auto last_line = std::make_shared<double>(0.0);
  return [start, last_line](std::size_t cases) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (elapsed - *last_line < 5.0) return;
    *last_line = elapsed;
    fmt::print(stderr, "loading the suite: {} scenarios built, {}\n", cases, Clock(elapsed));
    std::fflush(stderr);
  };
}

std::function<void(std::size_t, std::size_t, double)> ProgressBar(bool quiet) {
  if (quiet) return nullptr;
  const bool tty = isatty(fileno(stderr)) != 0;
  auto last_line = std::make_shared<double>(-1e9);
  return [tty, last_line](std::size_t done, std::size_t total, double elapsed) {
    const double fraction =
        total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
    const std::string eta =
        done == 0 ? "?" : Clock(elapsed * (1.0 - fraction) / std::max(fraction, 1e-9));
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    const std::string line =
        fmt::format("[{}{}] {}/{} runs  elapsed {}  ETA {}", std::string(filled, '#'),
                    std::string(kWidth - filled, '.'), done, total, Clock(elapsed), eta);
    if (tty) {
      fmt::print(stderr, "\r{}{}", line, done == total ? "\n" : "");
    } else if (done == total || elapsed - *last_line >= 10.0) {
      // Logs (CI) get a line every 10 s instead of a redrawn bar.
      *last_line = elapsed;
      fmt::print(stderr, "{}\n", line);
    }
    std::fflush(stderr);
  };
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteOutputs(const std::string& out_dir, const std::string& suite_name,
                  const bench::RunTable& table, const std::vector<bench::SkippedRow>& skipped) {
  const fs::path out(out_dir);
  bench::WriteFileAtomic((out / "runs.csv").string(), bench::FormatCsv(table));
  bench::WriteFileAtomic((out / "skipped.csv").string(), bench::SkippedCsv(skipped));
  bench::WriteFileAtomic((out / "summary.md").string(),
                         bench::SummaryMarkdown(suite_name, table, skipped));
}

int Merge(const BenchOptions& options) {
  std::vector<bench::RunTable> tables;
  std::vector<bench::SkippedRow> skipped;
  std::set<std::pair<std::string, std::string>> seen_skipped;
  bench::RunTable merged;
  try {
    if (options.out_dir.empty()) {
      throw InputError("<command line>", 0, "--out", "--merge needs --out DIR");
    }
    for (const std::string& file : options.merge) {
      tables.push_back(bench::ParseCsv(ReadText(file), file));
      const fs::path skipped_path = fs::path(file).parent_path() / "skipped.csv";
      std::error_code error;
      if (fs::is_regular_file(skipped_path, error)) {
        for (const bench::SkippedRow& row :
             bench::ParseSkippedCsv(ReadText(skipped_path.string()), skipped_path.string())) {
          if (seen_skipped.insert({row.source, row.reason}).second) skipped.push_back(row);
        }
      }
    }
    merged = bench::MergeTables(tables, options.merge);
  } catch (const std::exception& e) {  // InputError, or e.g. a filesystem error
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  std::string suite_name = "merged";
  for (std::size_t i = 0; i < merged.header.size(); ++i) {
    if (merged.header[i] == "suite" && !merged.rows.empty()) suite_name = merged.rows[0][i];
  }
  try {
    WriteOutputs(options.out_dir, suite_name, merged, skipped);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: writing {}: {}\n", options.out_dir, e.what());
    return kExitBadInput;
  }
  MakePlots(options, options.out_dir);
  if (!options.quiet) {
    fmt::print("merged {} runs from {} files into {}\n", merged.rows.size(), options.merge.size(),
               options.out_dir);
  }
  return kExitOk;
}

int Execute(const BenchOptions& options) {
  if (!options.merge.empty()) return Merge(options);
  bench::Suite suite;
  std::vector<bench::RunSpec> runs;
  int shard_k = 1;
  int shard_n = 1;
  LoadOptions load;
  load.data_dir = ResolveDataDir(options.data_dir);
  try {
    if (options.suite_path.empty()) {
      throw InputError("<command line>", 0, "SUITE", "give a suite file or --merge CSV...");
    }
    if (options.jobs < 0) throw InputError("<command line>", 0, "--jobs", "must be >= 1");
    ParseShard(options.shard, &shard_k, &shard_n);
    suite = bench::LoadSuite(options.suite_path, load, LoadProgress(options.quiet));
    runs = bench::PlanRuns(suite, shard_k, shard_n);
  } catch (const std::exception& e) {  // InputError, or e.g. a filesystem or YAML error
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  std::string out_dir = options.out_dir;
  if (out_dir.empty()) {
    out_dir = (fs::path("bench-out") / suite.name).string();
    if (shard_n > 1) out_dir += fmt::format("-shard-{}-of-{}", shard_k, shard_n);
  }
  // The runner never starts more threads than runs (or kMaxJobs): say what it will use.
  const int asked = options.jobs > 0
                        ? options.jobs
                        : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int jobs = static_cast<int>(
      std::max<std::size_t>(1, std::min({static_cast<std::size_t>(asked), runs.size(),
                                         static_cast<std::size_t>(bench::kMaxJobs)})));
  if (!options.quiet) {
    const std::string variants =
        suite.variants.size() > 1 ? fmt::format(" x {} variants", suite.variants.size()) : "";
    fmt::print(stderr, "suite {}: {} scenarios{} x {} planners x {} seeds = {} runs{}; {} jobs\n",
               suite.name, suite.cases.size(), variants, suite.planners.size(),
               suite.seeds.size(),
               suite.cases.size() * suite.variants.size() * suite.planners.size() *
                   suite.seeds.size(),
               shard_n > 1 ? fmt::format(" (shard {}/{}: {})", shard_k, shard_n, runs.size()) : "",
               jobs);
    if (!suite.skipped.empty()) {
      fmt::print(stderr, "skipped {} MovingAI rows ({})\n", suite.skipped.size(),
                 options.dry_run ? "a run lists them in skipped.csv and summary.md"
                                 : "see skipped.csv and summary.md");
    }
  }
  if (options.dry_run) return kExitOk;

  bench::RunnerOptions runner;
  runner.jobs = jobs;
  runner.dump_dir = options.dump_dir;
  runner.traces_dir = options.traces_dir;
  runner.git_revision = bench::GitRevision(ExecutableDir());
  runner.load = load;
  runner.progress = ProgressBar(options.quiet);
  // Rows as runs finish, for a run that kills the process (docs/benchmarks.md); removed
  // once runs.csv is written.
  const fs::path partial = fs::path(out_dir) / "runs.partial.csv";
  runner.partial_csv_path = partial.string();
  bench::RunTable table;
  table.header = bench::CsvColumns();
  std::vector<std::string> dump_errors;
  try {
    table.rows = bench::RunSuite(suite, runs, runner, &dump_errors);
    WriteOutputs(out_dir, suite.name, table, suite.skipped);
    std::error_code ignored;
    fs::remove(partial, ignored);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  }
  MakePlots(options, out_dir);
  if (!dump_errors.empty()) {
    // The runs and their results are fine (written above); the command still failed.
    constexpr std::size_t kShown = 5;
    for (std::size_t i = 0; i < std::min(kShown, dump_errors.size()); ++i) {
      fmt::print(stderr, "error: {}\n", dump_errors[i]);
    }
    // Messages start "cannot write dump file" or "cannot write traces into" (runner.cc).
    const auto traces = static_cast<std::size_t>(
        std::count_if(dump_errors.begin(), dump_errors.end(), [](const std::string& message) {
          return message.rfind("cannot write traces", 0) == 0;
        }));
    if (dump_errors.size() > traces) {
      fmt::print(stderr,
                 "error: {} of {} dump files could not be written ({}/runs.csv is complete)\n",
                 dump_errors.size() - traces, runs.size(), out_dir);
    }
    if (traces > 0) {
      fmt::print(stderr,
                 "error: {} of {} trace folders could not be written ({}/runs.csv is complete)\n",
                 traces, runs.size(), out_dir);
    }
    return kExitBadInput;
  }
  if (!options.quiet) {
    const auto outcome = static_cast<std::size_t>(
        std::find(table.header.begin(), table.header.end(), "outcome") - table.header.begin());
    std::size_t errors = 0;
    for (const bench::CsvRow& row : table.rows) errors += row[outcome] == "error" ? 1 : 0;
    if (errors > 0)
      fmt::print(stderr, "warning: {} runs ended in an error (see runs.csv)\n", errors);
    fmt::print("wrote {}/runs.csv, summary.md, skipped.csv{}\n", out_dir,
               options.no_plots ? "" : " and plots");
  }
  return kExitOk;
}

}  // namespace

void AddBenchCommand(CLI::App& app, int* exit_code) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* command = app.add_subcommand(
      "bench",
      "Run a benchmark suite: every scenario x planner x seed to runs.csv, summary.md "
      "and plots");
  command->footer(
      "Exit codes: 0 = all runs done and written (whatever their outcomes), 1 = bad input or\n"
      "I/O error (also a --dump file or --traces folder that could not be written; runs.csv\n"
      "is still complete).\n"
      "See docs/benchmarks.md.\n"
      "Examples:\n"
      "  centibug bench suites/quick.yaml --jobs 2\n"
      "  centibug bench suites/full.yaml --shard 3/8 --out bench-out/full-3\n"
      "  centibug bench --merge bench-out/full-*/runs.csv --out bench-out/full");
  command->add_option("suite", options->suite_path, "Suite YAML file");
  command->add_option("--out", options->out_dir,
                      "Output folder (default bench-out/<suite name>, with -shard-K-of-N)");
  command->add_option("--jobs,-j", options->jobs, "Worker threads (default: hardware threads)")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  command->add_option("--shard", options->shard,
                      "Run only shard K of N (runs whose index % N == K - 1), e.g. 2/8");
  command
      ->add_option("--merge", options->merge,
                   "Join these shard runs.csv files (with --out) instead of running")
      ->expected(1, -1);
  command->add_option("--dump", options->dump_dir,
                      "Also write every run's scenario YAML here (`centibug run` reproduces it)");
  command->add_option("--traces", options->traces_dir,
                      "Also write every run's trace.csv and result.json (as `centibug run` does) "
                      "into DIR/<the --dump file name without .yaml>/");
  command->add_flag("--no-plots", options->no_plots, "Do not call scripts/plot_bench.py");
  command->add_option(
      "--plot-script", options->plot_script,
      "Path of plot_bench.py (default: found next to the executable's source tree)");
  command->add_option("--data-dir", options->data_dir, kDataDirHelp);
  command->add_flag("--dry-run", options->dry_run, "Load the suite, print the run count, stop");
  command->add_flag("--quiet,-q", options->quiet, "No progress bar or summary line");
  command->callback([options, exit_code]() { *exit_code = Execute(*options); });
}

}  // namespace centibug::cli
