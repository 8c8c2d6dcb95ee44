// Batch benchmarks (docs/benchmarks.md): a suite file names scenarios (files, seeded
// generators, MovingAI rows), planners and seeds; the runner simulates every combination on
// a thread pool and writes runs.csv, summary.md and plots.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "centibug/planner.h"
#include "centibug/scenario.h"

namespace centibug::bench {

/// One scenario of a suite, kept as YAML text so that every case (file, generated or
/// MovingAI) goes through ParseScenario's validation and can be dumped as a file.
struct BenchCase {
  std::string family;    ///< "canonical", "rects", "indoor", "traps", "mazes", "movingai", ...
  std::string name;      ///< unique within the suite (the scenario's `name`)
  std::string yaml;      ///< scenario text
  std::string source;    ///< file name for error messages (a file path or "<suite>:<case>")
  std::string base_dir;  ///< relative paths in `yaml` resolve against this folder
  std::optional<double> octile_m;  ///< [m] published MovingAI optimal length x cell_size
  /// Where the suite file asked for this case, for errors about the case as a whole.
  std::string suite_file;
  int suite_line = 0;
  std::string suite_field;
};

/// A planner entry: `name` is what the summaries show, so one type may appear twice.
struct PlannerEntry {
  std::string name;
  std::string type;
  PlannerParams params;  ///< as given (the runner resolves defaults)
};

/// Per-run simulated time limit:
///   min(scenario's sim.max_time, max_time_s, max(min_time_s, optimal_factor * L / speed))
/// where L is the optimal reference length (else the MovingAI octile length); the last term
/// only applies when optimal_factor > 0 and L is known.
struct TimeLimit {
  double max_time_s = 600.0;    ///< [s]
  double optimal_factor = 0.0;  ///< [-] 0 = off
  double min_time_s = 30.0;     ///< [s]
};

/// A MovingAI row that could not become a case (e.g. no start heading fits the chain).
struct SkippedRow {
  std::string source;  ///< e.g. "room-32-32-4-random-1.scen row 17"
  std::string reason;
};

/// One setting of the suite's `variants:` axis (docs/benchmarks.md): scenario overrides
/// deep-merged onto every case's YAML (maps key by key, scalars and lists replaced) before
/// ParseScenario reads it. A suite without `variants:` has the one variant "default" with no
/// overrides, whose runs are exactly the runs of a suite without the axis.
struct Variant {
  std::string name = "default";  ///< letters, digits, _ . - (runs.csv's `variant` column)
  std::string overrides;         ///< a YAML mapping in scenario syntax; "" = none
  /// Where the suite file gives the variant, for errors.
  std::string suite_file;
  int suite_line = 0;
  std::string suite_field;
};

struct Suite {
  std::string name;
  std::string description;
  std::string source;  ///< the suite file
  std::vector<BenchCase> cases;
  std::vector<Variant> variants = {Variant{}};  ///< never empty
  std::vector<PlannerEntry> planners;
  std::vector<std::uint64_t> seeds;
  TimeLimit limit;
  std::vector<SkippedRow> skipped;
};

/// Reads and expands a suite file: globs, generators and MovingAI rows become cases, and
/// every case is parsed once with ParseScenario. Throws InputError (file:line:field) for
/// unknown keys, wrong types, bad values, duplicate names and cases that fail validation.
/// `progress`, when given, is called with the number of cases built so far every
/// kLoadProgressEvery cases (a suite of 100,000 generated worlds takes minutes to load).
using SuiteLoadProgress = std::function<void(std::size_t cases)>;
inline constexpr std::size_t kLoadProgressEvery = 250;
Suite LoadSuite(const std::string& path, const LoadOptions& options = {},
                const SuiteLoadProgress& progress = {});
/// The same from text; relative paths resolve against `base_dir`.
Suite ParseSuite(const std::string& yaml_text, const std::string& source_name,
                 const std::string& base_dir, const LoadOptions& options = {},
                 const SuiteLoadProgress& progress = {});

/// The scenario text of `bench_case` under `variant`: the case's own text when the variant
/// has no overrides, else the deep merge of the overrides onto it, emitted as YAML (quoted
/// scalars stay strings). A pure function of its arguments. Throws InputError only for
/// overrides that are not YAML (ParseSuite has already checked every case x variant).
std::string VariantYaml(const BenchCase& bench_case, const Variant& variant);

// --- generators ---------------------------------------------------------------------------

/// A generator family's numeric parameter (as in the suite's generators[i].params).
struct GeneratorParam {
  std::string name;
  double default_value = 0.0;
  double min_value = 0.0;
  double max_value = 0.0;
  std::string help;
  bool integer = false;  ///< the value must be a whole number
};

struct GeneratorInfo {
  std::string family;  ///< "rects", "indoor", "traps", "mazes"
  std::string summary;
  std::vector<GeneratorParam> params;
  /// Scenario YAML for one case; `params` holds every declared parameter.
  std::string (*generate)(const std::string& name, std::uint64_t seed,
                          const std::map<std::string, double>& params) = nullptr;
  /// (lower, upper) parameter pairs that must satisfy lower <= upper once resolved, e.g.
  /// ("min_size", "max_size").
  std::vector<std::pair<std::string, std::string>> ordered_pairs;
};

const std::vector<GeneratorInfo>& Generators();
const GeneratorInfo* FindGenerator(const std::string& family);
/// One given parameter on its own: a declared name, in range, whole if it must be. Throws
/// std::invalid_argument naming the parameter.
void CheckGeneratorParam(const GeneratorInfo& info, const std::string& name, double value);
/// Every declared parameter: defaults filled in, `given` checked (names, ranges, integers)
/// and the resolved values checked against info.ordered_pairs (a given min above the max, or
/// above the max's default, is an error, never silently widened); throws
/// std::invalid_argument naming the parameter(s).
std::map<std::string, double> ResolveGeneratorParams(const GeneratorInfo& info,
                                                     const std::map<std::string, double>& given);
/// Scenario YAML of case `index` (0-based) of a generator entry with `seed`: a pure function
/// of its arguments. Missing params take their defaults; throws std::invalid_argument for
/// unknown names or out-of-range values. The case is named "<family>-<seed>-<index>".
std::string GenerateCase(const GeneratorInfo& info, std::uint64_t seed, int index,
                         const std::map<std::string, double>& params);

// --- runner -------------------------------------------------------------------------------

/// One (case, variant, planner, seed) combination; `index` is its position in the full run
/// order (cases, then variants, then planners, then seeds), so the runs of one case x variant
/// are adjacent and its prepared world is released after them.
struct RunSpec {
  std::size_t index = 0;
  std::size_t total = 0;  ///< runs in the whole suite (all shards): runs.csv's runs_total
  std::size_t case_index = 0;
  std::size_t variant_index = 0;
  std::size_t planner_index = 0;
  std::uint64_t seed = 0;
};

/// Every run of the suite, or shard K of N (1-based K): the runs with index % N == K - 1.
std::vector<RunSpec> PlanRuns(const Suite& suite, int shard_k = 1, int shard_n = 1);

/// One row of runs.csv: column name -> text, in kCsvColumns order.
using CsvRow = std::vector<std::string>;
/// The columns of runs.csv (docs/benchmarks.md).
const std::vector<std::string>& CsvColumns();
/// Columns that hold wall-clock measurements (differ between otherwise identical runs).
bool IsWallClockColumn(const std::string& column);

/// The most worker threads RunSuite starts, whatever RunnerOptions::jobs asks for.
inline constexpr int kMaxJobs = 256;

struct RunnerOptions {
  /// Worker threads (>= 1); RunSuite uses min(jobs, runs, kMaxJobs).
  int jobs = 1;
  /// Non-empty: write every run's scenario YAML here, as
  /// `<run index, zero-padded>__<scenario>__<planner>__s<seed>.yaml` (the run index keeps
  /// names distinct when sanitising maps two planner names to the same text).
  std::string dump_dir;
  /// Non-empty: write every run's trace.csv and result.json (as `centibug run --out` writes
  /// them) into `<traces_dir>/<the dump file's name without .yaml>/`. A folder that cannot be
  /// written is reported like a dump file (dump_errors) and never changes the run's row.
  std::string traces_dir;
  std::string git_revision = "unknown";
  LoadOptions load;
  /// Non-empty: write the CSV header here at the start and append every run's row as soon as
  /// the run ends (in the order runs finish, flushed), so that a run that kills the process
  /// (a signal: segfault, abort) leaves the finished rows behind. Throws std::runtime_error
  /// before any run when the file cannot be created.
  std::string partial_csv_path;
  /// Called from the runner's own thread about 5 times a second and at the end:
  /// (runs done, runs total, seconds elapsed).
  std::function<void(std::size_t, std::size_t, double)> progress;
};

/// Runs `runs` and returns one CSV row per run, in the order of `runs` whatever the number
/// of jobs. Traces are dropped after their metrics (scans are never recorded). A run that
/// throws (anything, from the planner, the simulator or the metrics) gets outcome "error"
/// and the message as reason, and the other runs go on. A dump file that cannot be written
/// never changes the run's row: its message (naming the file) is appended to `dump_errors`
/// in run order, or, when `dump_errors` is null, the first one is thrown as
/// std::runtime_error after every run has finished. Throws std::system_error only when not a
/// single worker thread can be started.
std::vector<CsvRow> RunSuite(const Suite& suite, const std::vector<RunSpec>& runs,
                             const RunnerOptions& options,
                             std::vector<std::string>* dump_errors = nullptr);

// --- results ------------------------------------------------------------------------------

struct RunTable {
  std::vector<std::string> header;
  std::vector<CsvRow> rows;
  /// ParseCsv only: the 1-based line each row starts on in its file (a quoted field may span
  /// lines), for error messages; empty for tables built in memory.
  std::vector<int> lines;
};

std::string FormatCsv(const RunTable& table);
/// One CSV record (RFC 4180 quoting) with its line break.
std::string FormatCsvRecord(const std::vector<std::string>& fields);
/// Parses runs.csv text (RFC 4180 quoting). Throws InputError(file, line, "", ...).
RunTable ParseCsv(const std::string& text, const std::string& source_name);
/// Joins shard tables: headers must be equal, run keys (suite, scenario, variant when the
/// column exists, planner, seed) and
/// run indices unique, every row must give the same runs_total N and the run indices must be
/// exactly 0..N-1 (a missing shard is an error naming how many runs are missing and the first
/// missing index); rows come out sorted by run index. Throws InputError.
RunTable MergeTables(const std::vector<RunTable>& tables, const std::vector<std::string>& names);

std::string SkippedCsv(const std::vector<SkippedRow>& skipped);
std::vector<SkippedRow> ParseSkippedCsv(const std::string& text, const std::string& source_name);

/// summary.md: per planner and per planner x family statistics, and the skipped rows; with
/// more than one value in the `variant` column also per planner x variant, with the
/// difference to the first variant.
std::string SummaryMarkdown(const std::string& suite_name, const RunTable& table,
                            const std::vector<SkippedRow>& skipped);

/// Creates the folder of `path`, then WriteFileAtomically (output.h). Throws
/// std::runtime_error.
void WriteFileAtomic(const std::string& path, const std::string& text);

/// `git rev-parse --short HEAD` run in `dir`, or "unknown".
std::string GitRevision(const std::string& dir);

}  // namespace centibug::bench
