// One fuzz input through one reader: the code path of each libFuzzer target in fuzz/, shared
// with tests/fuzz_regression_test.cc (which replays tests/data/fuzz-regressions/ and the seed
// corpora through the same functions in the normal GCC build). Header-only on purpose: the
// test links only `centibug`, so it includes this file by path.
//
// The contract every function checks (docs/fuzzing.md):
//   - bad input ends in centibug::InputError (file, line, field): the correct answer;
//   - anything else escaping (std::invalid_argument, std::out_of_range, std::logic_error,
//     std::bad_alloc, YAML::Exception, a plain std::runtime_error, ...) is a finding: bad
//     input must become InputError, and an accepted input must not fail later;
//   - after a scenario has been accepted, building its world may still reject it with an
//     InputError (the CLI treats that as bad input), but simulating it and computing its
//     metrics must not throw at all: outcomes are values (simulator.h). Such a throw is
//     reported as a fuzz::Finding (a std::logic_error), never as an InputError;
//   - a sanitizer report, a crash, a hang (> 10 s per input) or an out-of-memory is a
//     finding too (libFuzzer and ASan see those, not this code).
// Path-based readers get the bytes through a file in a per-process scratch folder under
// $TMPDIR (else /dev/shm, else /tmp), removed at normal exit.
#pragma once

#include <cxxabi.h>
#include <stdlib.h>  // mkdtemp (POSIX)

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <typeinfo>
#include <vector>

#include "centibug/bench.h"
#include "centibug/errors.h"
#include "centibug/metrics.h"
#include "centibug/motion_models.h"
#include "centibug/occupancy_grid.h"
#include "centibug/planner.h"
#include "centibug/reference.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"
#include "centibug/world.h"

#ifndef CENTIBUG_SOURCE_DIR
#error "fuzz_entry.h needs CENTIBUG_SOURCE_DIR (the repository root)"
#endif

namespace centibug::fuzz {

/// Something that is neither a clean result nor an InputError: always a bug.
class Finding : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Steps the `simulate` target runs at most per input (the issue: 50 simulated steps).
inline constexpr std::int64_t kMaxSimSteps = 50;

inline std::string SourceDir() { return CENTIBUG_SOURCE_DIR; }
/// The data directory every scenario and suite sees (`data:` paths, suite MovingAI maps):
/// small redistributable fixtures in fuzz/data, so runs never depend on ../shared/data.
inline std::string DataDir() { return SourceDir() + "/fuzz/data"; }

inline void WriteBytes(const std::string& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw std::runtime_error("fuzz harness: cannot write " + path);
}

/// A fresh folder for this process, removed when the process exits normally.
class ScratchDir {
 public:
  ScratchDir() {
    std::string base;
    if (const char* tmp = std::getenv("TMPDIR"); tmp != nullptr && *tmp != '\0') {
      base = tmp;
    } else {
      std::error_code error;
      base = std::filesystem::is_directory("/dev/shm", error) ? "/dev/shm" : "/tmp";
    }
    std::string pattern = base + "/centibug-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("fuzz harness: cannot create a folder under " + base);
    }
    path_ = pattern;
    // A valid image for the ros_map target's YAML to point at (`image: map.pgm`).
    std::string pgm = "P5\n4 4\n255\n";
    for (int i = 0; i < 16; ++i) pgm += static_cast<char>(i % 5 == 0 ? 0 : 254);
    WriteBytes(File("map.pgm"), pgm);
  }
  ~ScratchDir() {
    std::error_code error;
    std::filesystem::remove_all(path_, error);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string File(const std::string& name) const { return path_ + "/" + name; }
  /// Writes `bytes` to `name` in the folder and returns its path.
  std::string Write(const std::string& name, std::string_view bytes) const {
    const std::string path = File(name);
    WriteBytes(path, bytes);
    return path;
  }

 private:
  std::string path_;
};

inline const ScratchDir& Scratch() {
  static const ScratchDir dir;
  return dir;
}

inline LoadOptions FuzzLoadOptions() {
  LoadOptions options;
  options.data_dir = DataDir();
  return options;
}

// --- one function per target -----------------------------------------------------------

/// scenario: ParseScenario (relative paths against scenarios/, as for the shipped files),
/// then BuildWorld and BuildProblem, which must accept whatever the loader accepted.
inline void ScenarioInput(std::string_view bytes) {
  const ScenarioDef scenario = ParseScenario(std::string(bytes), "fuzz-scenario.yaml",
                                             SourceDir() + "/scenarios", FuzzLoadOptions());
  const World world = BuildWorld(scenario);
  const Problem problem = BuildProblem(scenario);
  static_cast<void>(world);
  static_cast<void>(problem);
}

/// suite: ParseSuite (relative paths against suites/), then PlanRuns.
inline void SuiteInput(std::string_view bytes) {
  const bench::Suite suite = bench::ParseSuite(std::string(bytes), "fuzz-suite.yaml",
                                               SourceDir() + "/suites", FuzzLoadOptions());
  const std::vector<bench::RunSpec> runs = bench::PlanRuns(suite);
  static_cast<void>(runs);
}

/// ros_map: the bytes are the map_server .yaml; a valid 4 x 4 `map.pgm` lies next to it.
inline void RosMapInput(std::string_view bytes) {
  const std::string path = Scratch().Write("ros_map.yaml", bytes);
  const OccupancyGrid grid = LoadRosMap(path, !bytes.empty() && (bytes.back() & 1) != 0);
  static_cast<void>(grid.Bounds());
}

/// pgm: the bytes as the PGM image of a fixed valid map.yaml (RosMapFromPgm: what LoadRosMap
/// does after reading the image; the YAML is parsed once, not per input).
inline void PgmInput(std::string_view bytes) {
  static const RosMapYaml map = ParseRosMapYaml(
      "image: input.pgm\nresolution: 0.05\norigin: [-1.0, -1.0, 0.0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
      "pgm_input.yaml");
  const OccupancyGrid grid = RosMapFromPgm(map, bytes, "input.pgm", bytes.size() % 2 == 1);
  static_cast<void>(grid.Bounds());
}

/// movingai_map: the bytes as a .map file, then one octile search between opposite corners
/// (the benchmark's use of a map).
inline void MovingAiMapInput(std::string_view bytes) {
  const std::string path = Scratch().Write("input.map", bytes);
  const OccupancyGrid grid = LoadMovingAiMap(path, 0.2, Vec2{0.0, 0.0});
  OctileSearch search(grid);
  static_cast<void>(search.Length(0, 0, grid.width() - 1, grid.height() - 1));
}

/// movingai_scen: the bytes as a .scen file.
inline void MovingAiScenInput(std::string_view bytes) {
  const std::string path = Scratch().Write("input.scen", bytes);
  const std::vector<MovingAiScenRow> rows = LoadMovingAiScen(path);
  static_cast<void>(rows);
}

/// eth_tracks: the bytes as an ETH BIWI file, then the crowd the scenario loader would make
/// (defaults, and once more with a region, a rotation and a cap) sampled at a few times.
inline void EthTracksInput(std::string_view bytes) {
  const std::string path = Scratch().Write("input.txt", bytes);
  const std::vector<Track> tracks = LoadEthTracks(path);
  CrowdOptions shifted;
  shifted.time_offset = 4.0;
  shifted.region = Aabb{Vec2{-5.0, -5.0}, Vec2{5.0, 5.0}};
  shifted.rotate = 0.5;
  shifted.translate = Vec2{1.0, -1.0};
  shifted.max_pedestrians = 3;
  for (const CrowdOptions& options : {CrowdOptions{}, shifted}) {
    const std::vector<MovingDisc> crowd = MakeCrowd(tracks, options);
    for (const MovingDisc& disc : crowd) {
      for (const double t : {-1.0, 0.0, 0.2, 0.4, 1.0, 10.0, 1e6}) {
        static_cast<void>(disc.motion->PoseAt(t));
      }
      static_cast<void>(disc.motion->MaxSpeed());
    }
  }
}

/// runs_csv: what `centibug bench --merge` does with one runs.csv (ParseCsv, MergeTables,
/// SummaryMarkdown), and ParseSkippedCsv, which reads skipped.csv with the same parser.
inline void RunsCsvInput(std::string_view bytes) {
  const std::string text(bytes);
  try {
    const std::vector<bench::SkippedRow> skipped = bench::ParseSkippedCsv(text, "skipped.csv");
    static_cast<void>(bench::SummaryMarkdown("fuzz", bench::RunTable{}, skipped));
  } catch (const InputError&) {
    // Expected for most inputs; the runs.csv path below is the main one.
  }
  const bench::RunTable table = bench::ParseCsv(text, "runs.csv");
  const bench::RunTable merged = bench::MergeTables({table}, {"runs.csv"});
  static_cast<void>(bench::SummaryMarkdown("fuzz", merged, {}));
}

/// simulate: ParseScenario -> BuildWorld -> a Simulator run capped at kMaxSimSteps steps ->
/// ComputeMetrics, as `centibug run` does (without writing files).
inline void SimulateInput(std::string_view bytes) {
  ScenarioDef scenario = ParseScenario(std::string(bytes), "fuzz-simulate.yaml",
                                       SourceDir() + "/scenarios", FuzzLoadOptions());
  scenario.sim.max_steps = std::min(scenario.sim.max_steps, kMaxSimSteps);
  const World world = BuildWorld(scenario);
  try {
    Simulator simulator(world, BuildProblem(scenario), scenario.sim,
                        MakePlanner(scenario.planner.type, scenario.planner.params));
    const Trace trace = simulator.Run();
    const Metrics metrics = ComputeMetrics(scenario, trace);
    static_cast<void>(metrics);
    static_cast<void>(TraceHash(trace));
  } catch (const InputError& e) {
    throw Finding(std::string("InputError from the simulation of an accepted scenario: ") +
                  e.what());
  }
}

// --- the registry and the verdict --------------------------------------------------------

using InputFunction = void (*)(std::string_view);

struct TargetInfo {
  const char* name;
  InputFunction run;
};

inline const std::vector<TargetInfo>& Targets() {
  static const std::vector<TargetInfo> targets = {
      {"scenario", ScenarioInput},        {"suite", SuiteInput},
      {"ros_map", RosMapInput},           {"pgm", PgmInput},
      {"movingai_map", MovingAiMapInput}, {"movingai_scen", MovingAiScenInput},
      {"eth_tracks", EthTracksInput},     {"runs_csv", RunsCsvInput},
      {"simulate", SimulateInput},
  };
  return targets;
}

inline const TargetInfo* FindTarget(std::string_view name) {
  for (const TargetInfo& target : Targets()) {
    if (name == target.name) return &target;
  }
  return nullptr;
}

/// The readable name of an exception's dynamic type, e.g. "std::invalid_argument".
inline std::string TypeName(const std::exception& e) {
  int status = 0;
  char* name = abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status);
  std::string result = status == 0 && name != nullptr ? name : typeid(e).name();
  std::free(name);
  return result;
}

/// "" when `run(bytes)` returned or threw InputError (the accepted answers), else what went
/// wrong: the exception's type and message.
inline std::string Verdict(InputFunction run, std::string_view bytes) {
  try {
    run(bytes);
  } catch (const InputError&) {
    return "";
  } catch (const std::exception& e) {
    return "uncaught " + TypeName(e) + ": " + e.what();
  } catch (...) {
    return "uncaught exception of a non-std type";
  }
  return "";
}

/// libFuzzer's entry for one target: a finding prints its verdict and aborts, which libFuzzer
/// reports as a crash and saves the input as crash-<sha1>.
inline int RunFuzzerInput(InputFunction run, const char* target, const std::uint8_t* data,
                          std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::string verdict = Verdict(run, bytes);
  if (!verdict.empty()) {
    std::fprintf(stderr, "==centibug-fuzz== %s: %s\n", target, verdict.c_str());
    std::fflush(stderr);
    std::abort();
  }
  return 0;
}

}  // namespace centibug::fuzz
