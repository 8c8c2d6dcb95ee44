// End-to-end tests of `centibug optimal` (map + .scen mode, option checks) and `centibug
// bench` (shard merges, dumps, traces, job counts): exit codes and what the summaries claim.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_runner.h"

namespace {

using centibug_test::CliResult;
using centibug_test::Quote;
using centibug_test::ReadFile;
namespace fs = std::filesystem;

class BenchCliTest : public centibug_test::CliFixture {
 protected:
  // An open 6 x 6 MovingAI map and a .scen with two rows across it.
  std::string MapAndScenArgs() const {
    std::string map = "type octile\nheight 6\nwidth 6\nmap\n";
    for (int row = 0; row < 6; ++row) map += "......\n";
    const fs::path map_path = Write("open.map", map);
    const fs::path scen_path = Write("open.scen",
                                     "version 1\n"
                                     "4\topen.map\t6\t6\t1\t1\t4\t4\t4.24264069\n"
                                     "3\topen.map\t6\t6\t1\t2\t4\t2\t3.00000000\n");
    return "--map " + Quote(map_path.string()) + " --scen " + Quote(scen_path.string());
  }
};

TEST_F(BenchCliTest, OptimalMapScenCountsRowsTheDiscCannotDo) {
  // A 0.1 m disc fits everywhere on a 1 m grid: every row found.
  const CliResult small = Run("optimal " + MapAndScenArgs() + " --radius 0.1");
  ASSERT_EQ(small.exit_code, 0) << small.err;
  EXPECT_NE(small.out.find("summary: 2 rows,"), std::string::npos) << small.out;
  EXPECT_NE(small.out.find(", 0 rows not found"), std::string::npos) << small.out;
  // A 2 m disc cannot sit at a start 1.5 m from the framed map's edge: no row is found, and the
  // summary says so.
  const CliResult big = Run("optimal " + MapAndScenArgs() + " --radius 2");
  ASSERT_EQ(big.exit_code, 0) << big.err;
  EXPECT_NE(big.out.find("none ("), std::string::npos) << big.out;
  EXPECT_NE(big.out.find(", 2 rows not found"), std::string::npos) << big.out;
}

TEST_F(BenchCliTest, OptimalRejectsRadiusThatIsNotAFinitePositiveNumber) {
  for (const char* radius : {"nan", "inf", "-inf", "0", "-0.5"}) {
    const CliResult result = Run("optimal " + MapAndScenArgs() + " --radius " + radius);
    EXPECT_EQ(result.exit_code, 1) << radius << "\n" << result.out;
    EXPECT_NE(result.err.find("--radius"), std::string::npos) << radius << "\n" << result.err;
    EXPECT_EQ(result.out.find("summary:"), std::string::npos) << radius << "\n" << result.out;
  }
}

// 4 short runs: 2 planners x 2 seeds on one generated U trap.
std::string TinySuiteText() {
  return "name: tiny\ngenerators: [{type: traps, count: 1, seed: 3}]\n"
         "planners: [mcsb, bug2]\nseeds: [1, 2]\nlimits: {max_time_s: 20}\n";
}

TEST_F(BenchCliTest, MergeOfSomeShardsFailsAndWritesNothing) {
  const fs::path suite = Write("suite.yaml", TinySuiteText());
  for (int k = 1; k <= 3; ++k) {
    const fs::path out = dir_ / ("shard" + std::to_string(k));
    const CliResult shard = Run("bench " + Quote(suite.string()) + " --shard " + std::to_string(k) +
                                "/3 --jobs 1 --no-plots -q --out " + Quote(out.string()));
    ASSERT_EQ(shard.exit_code, 0) << shard.err;
  }
  auto csv = [&](int shard) {
    return Quote((dir_ / ("shard" + std::to_string(shard)) / "runs.csv").string());
  };
  const fs::path partial = dir_ / "partial";
  const CliResult two = Run("bench --merge " + csv(1) + " " + csv(3) + " --no-plots -q --out " +
                            Quote(partial.string()));
  EXPECT_EQ(two.exit_code, 1) << two.out;
  // Shard 2 of 3 holds run 1 only.
  EXPECT_NE(two.err.find("1 of 4 runs are missing (the first is run 1)"), std::string::npos)
      << two.err;
  EXPECT_FALSE(fs::exists(partial / "runs.csv"));
  const fs::path all = dir_ / "all";
  const CliResult three = Run("bench --merge " + csv(1) + " " + csv(2) + " " + csv(3) +
                              " --no-plots -q --out " + Quote(all.string()));
  EXPECT_EQ(three.exit_code, 0) << three.err;
  EXPECT_TRUE(fs::exists(all / "runs.csv"));
}

TEST_F(BenchCliTest, UnwritableDumpFailsTheCommandButNotTheRuns) {
  const fs::path suite = Write("suite.yaml", TinySuiteText());
  const fs::path blocker = Write("dumps", "a file where the dump folder should be\n");
  const fs::path out = dir_ / "out";
  const CliResult result =
      Run("bench " + Quote(suite.string()) + " --jobs 2 --no-plots -q --dump " +
          Quote(blocker.string()) + " --out " + Quote(out.string()));
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("cannot write dump file " +
                            (blocker / "0__traps-3-0__mcsb__s1.yaml").string()),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("4 of 4 dump files could not be written"), std::string::npos)
      << result.err;
  // runs.csv is complete and no run became an 'error'.
  const std::string csv = ReadFile(out / "runs.csv");
  int lines = 0;
  for (const char c : csv) lines += c == '\n' ? 1 : 0;
  EXPECT_EQ(lines, 1 + 4) << csv;
  EXPECT_EQ(csv.find(",error,"), std::string::npos) << csv;
}

// Drops the lines of result.json that differ between two runs of one scenario: the wall
// clock and the path the scenario was read from.
std::string WithoutWallClockAndSource(const std::string& json) {
  std::string out;
  std::size_t begin = 0;
  while (begin < json.size()) {
    std::size_t end = json.find('\n', begin);
    if (end == std::string::npos) end = json.size();
    const std::string line = json.substr(begin, end - begin);
    if (line.find("\"planner_us_per_step\"") == std::string::npos &&
        line.find("\"scenario_source\"") == std::string::npos) {
      out += line + "\n";
    }
    begin = end + 1;
  }
  return out;
}

TEST_F(BenchCliTest, TracesAreWhatCentibugRunWritesForTheDumpedScenario) {
  const fs::path suite = Write("suite.yaml", TinySuiteText());
  const fs::path plain = dir_ / "plain";
  ASSERT_EQ(Run("bench " + Quote(suite.string()) + " --jobs 2 --no-plots -q --out " +
                Quote(plain.string()))
                .exit_code,
            0);
  const fs::path out = dir_ / "out";
  const fs::path dumps = dir_ / "dumps";
  const fs::path traces = dir_ / "traces";
  const CliResult result =
      Run("bench " + Quote(suite.string()) + " --jobs 2 --no-plots -q --out " +
          Quote(out.string()) + " --dump " + Quote(dumps.string()) + " --traces " +
          Quote(traces.string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  // The runs are the same with and without --traces: compare the trace hashes (the last
  // column; the wall-clock columns differ from run to run).
  auto hashes = [](const std::string& csv) {
    std::string column;
    std::size_t begin = 0;
    while (begin < csv.size()) {
      const std::size_t end = csv.find('\n', begin);
      const std::string line = csv.substr(begin, end - begin);
      column += line.substr(line.rfind(',') + 1) + "\n";
      begin = end == std::string::npos ? csv.size() : end + 1;
    }
    return column;
  };
  EXPECT_EQ(hashes(ReadFile(out / "runs.csv")), hashes(ReadFile(plain / "runs.csv")));
  int folders = 0;
  for (const auto& entry : fs::directory_iterator(traces)) {
    ++folders;
    const std::string stem = entry.path().filename().string();
    const fs::path dump = dumps / (stem + ".yaml");
    ASSERT_TRUE(fs::exists(dump)) << stem;
    const fs::path rerun = dir_ / ("rerun-" + stem);
    const CliResult again =
        Run("run " + Quote(dump.string()) + " --quiet --out " + Quote(rerun.string()));
    ASSERT_TRUE(again.exit_code == 0 || again.exit_code == 2) << again.err;
    EXPECT_EQ(ReadFile(entry.path() / "trace.csv"), ReadFile(rerun / "trace.csv")) << stem;
    EXPECT_EQ(WithoutWallClockAndSource(ReadFile(entry.path() / "result.json")),
              WithoutWallClockAndSource(ReadFile(rerun / "result.json")))
        << stem;
  }
  EXPECT_EQ(folders, 4);
  EXPECT_TRUE(fs::exists(traces / "3__traps-3-0__bug2__s2" / "trace.csv"));
}

TEST_F(BenchCliTest, UnwritableTracesFailTheCommandButNotTheRuns) {
  const fs::path suite = Write("suite.yaml", TinySuiteText());
  const fs::path blocker = Write("traces", "a file where the traces folder should be\n");
  const fs::path out = dir_ / "out";
  const CliResult result =
      Run("bench " + Quote(suite.string()) + " --jobs 2 --no-plots -q --traces " +
          Quote(blocker.string()) + " --out " + Quote(out.string()));
  EXPECT_EQ(result.exit_code, 1) << result.err;
  EXPECT_NE(result.err.find("cannot write traces into " +
                            (blocker / "0__traps-3-0__mcsb__s1").string()),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("4 of 4 trace folders could not be written"), std::string::npos)
      << result.err;
  EXPECT_EQ(result.err.find("dump files could not be written"), std::string::npos) << result.err;
  const std::string csv = ReadFile(out / "runs.csv");
  int lines = 0;
  for (const char c : csv) lines += c == '\n' ? 1 : 0;
  EXPECT_EQ(lines, 1 + 4) << csv;
  EXPECT_EQ(csv.find(",error,"), std::string::npos) << csv;
}

// 1 trap x 2 variants x 2 planners x 2 seeds = 8 runs.
std::string VariantSuiteText() {
  return "name: tinyvar\ngenerators: [{type: traps, count: 1, seed: 3}]\n"
         "variants:\n  - {name: clean}\n  - {name: noisy, sensor: {noise_stddev: 0.02}}\n"
         "planners: [mcsb, bug2]\nseeds: [1, 2]\nlimits: {max_time_s: 20}\n";
}

TEST_F(BenchCliTest, VariantsRunShardAndMergeWithAPerVariantSummary) {
  const fs::path suite = Write("suite.yaml", VariantSuiteText());
  const CliResult dry = Run("bench " + Quote(suite.string()) + " --dry-run -j 1");
  EXPECT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_NE(dry.err.find("1 scenarios x 2 variants x 2 planners x 2 seeds = 8 runs"),
            std::string::npos)
      << dry.err;
  const fs::path whole = dir_ / "whole";
  const CliResult run = Run("bench " + Quote(suite.string()) + " --jobs 2 --no-plots -q --out " +
                            Quote(whole.string()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_FALSE(fs::exists(whole / "runs.partial.csv"));  // removed once runs.csv is written
  const std::string csv = ReadFile(whole / "runs.csv");
  EXPECT_NE(csv.find(",scenario,variant,planner,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n4,8,tinyvar,traps,traps-3-0,noisy,mcsb,"), std::string::npos) << csv;
  const std::string summary = ReadFile(whole / "summary.md");
  EXPECT_NE(summary.find("## Per planner and variant"), std::string::npos) << summary;
  EXPECT_NE(summary.find("| mcsb / noisy | 2 |"), std::string::npos) << summary;
  // Three shards (each holds both variants), merged: the same summary.
  std::string shards;
  for (int k = 1; k <= 3; ++k) {
    const fs::path out = dir_ / ("shard" + std::to_string(k));
    const CliResult shard = Run("bench " + Quote(suite.string()) + " --shard " + std::to_string(k) +
                                "/3 --jobs 1 --no-plots -q --out " + Quote(out.string()));
    ASSERT_EQ(shard.exit_code, 0) << shard.err;
    shards += " " + Quote((out / "runs.csv").string());
  }
  const fs::path merged = dir_ / "merged";
  const CliResult merge =
      Run("bench --merge" + shards + " --no-plots -q --out " + Quote(merged.string()));
  ASSERT_EQ(merge.exit_code, 0) << merge.err;
  // Equal from the variant tables on (the tables before them hold wall-clock compute times).
  auto without_compute = [](const std::string& md) {
    return md.substr(md.find("## Per planner and variant"));
  };
  EXPECT_EQ(without_compute(ReadFile(merged / "summary.md")), without_compute(summary));
}

TEST_F(BenchCliTest, HugeJobCountRunsWithAtMostOneThreadPerRun) {
  const fs::path suite = Write("suite.yaml", TinySuiteText());
  const CliResult dry = Run("bench " + Quote(suite.string()) + " --jobs 100000 --dry-run");
  EXPECT_EQ(dry.exit_code, 0) << dry.err;
  EXPECT_NE(dry.err.find("= 4 runs; 4 jobs"), std::string::npos) << dry.err;
  const fs::path out = dir_ / "out";
  const CliResult result = Run("bench " + Quote(suite.string()) +
                               " --jobs 100000 --no-plots -q --out " + Quote(out.string()));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_TRUE(fs::exists(out / "runs.csv"));
}

}  // namespace
