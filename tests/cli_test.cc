// End-to-end tests of the `centibug` binary: exit codes, where messages go, and that bad
// input writes nothing.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "cli_runner.h"

namespace {

namespace fs = std::filesystem;

const char* const kOutputFiles[] = {"result.json", "trace.csv", "snapshots.svg", "player.html"};

// A small valid scenario in the format of scenarios/figure12.yaml. kBadLine is the 1-based
// line of the obstacle whose size MakeBad() breaks.
constexpr int kBadLine = 5;
std::string MinimalScenario(const std::string& size = "[0.2, 0.6]", double max_time = 600) {
  std::ostringstream text;
  text << "name: cli_minimal\n"
       << "description: \"one wall between start and goal\"\n"
       << "world:\n"
       << "  obstacles:\n"
       << "    - {type: rectangle, center: [1.5, 0.0], size: " << size << ", heading_deg: 0}\n"
       << "task:\n"
       << "  start: {x: 0.0, y: 0.0, heading_deg: 0}\n"
       << "  goal: [3.0, 0.5]\n"
       << "  goal_tolerance: 0.05\n"
       << "planner:\n"
       << "  type: mcsb\n"
       << "sim:\n"
       << "  dt: 0.05\n"
       << "  max_time: " << max_time << "\n"
       << "  seed: 1\n";
  return text.str();
}

using centibug_test::CliResult;
using centibug_test::Quote;
using centibug_test::ReadFile;

class CliTest : public centibug_test::CliFixture {
 protected:
  fs::path WriteScenario(const std::string& name, const std::string& text) const {
    return Write(name, text);
  }

  /// The shipped scenarios/open_field.yaml (a missing file fails the tests that use it).
  static fs::path OpenField() {
    return fs::path(CENTIBUG_SOURCE_DIR) / "scenarios" / "open_field.yaml";
  }
};

TEST_F(CliTest, CompareWritesOneSvgWithEveryPlanner) {
  const fs::path scenario = WriteScenario("compare.yaml", MinimalScenario());
  const fs::path out = dir_ / "cmp";
  const CliResult result =
      Run("compare " + Quote(scenario.string()) + " --planners mcsb --out " + Quote(out.string()));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  const std::string svg = ReadFile(out / "compare.svg");
  EXPECT_NE(svg.find("data-planner=\"mcsb\""), std::string::npos);
  EXPECT_NE(result.out.find("mcsb "), std::string::npos) << result.out;
}

TEST_F(CliTest, CompareUnknownPlannerWritesNothing) {
  const fs::path scenario = WriteScenario("compare.yaml", MinimalScenario());
  const fs::path out = dir_ / "cmp";
  const CliResult result = Run("compare " + Quote(scenario.string()) +
                               " --planners mcsb,nosuch --out " + Quote(out.string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("--planners"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("nosuch"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliTest, BenchRunsEverySeedAndWritesCsvAndSummary) {
  WriteScenario("one.yaml", MinimalScenario());
  const fs::path suite = WriteScenario(
      "suite.yaml",
      "name: smoke\nscenarios:\n  - one.yaml\nplanners: [mcsb, bug2]\nseeds: [1, 2]\n");
  const fs::path out = dir_ / "bench";
  const CliResult result = Run("bench " + Quote(suite.string()) + " --jobs 2 --no-plots -q --out " +
                               Quote(out.string()));
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string csv = ReadFile(out / "runs.csv");
  int lines = 0;
  for (const char c : csv) lines += c == '\n' ? 1 : 0;
  EXPECT_EQ(lines, 1 + 2 * 2) << csv;  // header + planners x seeds
  EXPECT_NE(csv.find(",mcsb,"), std::string::npos);
  EXPECT_NE(csv.find(",bug2,"), std::string::npos);
  EXPECT_NE(ReadFile(out / "summary.md").find("mcsb"), std::string::npos);
}

TEST_F(CliTest, BenchBadSuiteNamesFileLineAndFieldAndWritesNothing) {
  const fs::path suite =
      WriteScenario("bad_suite.yaml", "name: bad\nplanners: [mcsb]\nseeds: [1, -2]\n");
  const fs::path out = dir_ / "bench";
  const CliResult result = Run("bench " + Quote(suite.string()) + " --out " + Quote(out.string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("bad_suite.yaml:3:"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("seeds"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out / "runs.csv"));
}

TEST_F(CliTest, ValidateBadFileNamesFileAndLine) {
  const fs::path bad = WriteScenario("bad.yaml", MinimalScenario("[-1.0, 0.6]"));
  const CliResult result = Run("validate " + Quote(bad.string()));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("bad.yaml:" + std::to_string(kBadLine) + ":"), std::string::npos)
      << result.err;
  EXPECT_EQ(result.out.find("ok:"), std::string::npos) << result.out;
}

TEST_F(CliTest, ValidateYamlSyntaxErrorNamesFile) {
  const fs::path bad = WriteScenario("syntax.yaml", "name: [unclosed\nworld: {}\n");
  const CliResult result = Run("validate " + Quote(bad.string()));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_NE(result.err.find("syntax.yaml:"), std::string::npos) << result.err;
}

TEST_F(CliTest, ValidateGoodFile) {
  const fs::path good = OpenField();
  const CliResult result = Run("validate " + Quote(good.string()));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(result.out.rfind("ok: " + good.string() + " (", 0), 0u) << result.out;
  EXPECT_NE(result.out.find("planner mcsb"), std::string::npos) << result.out;
}

TEST_F(CliTest, ValidateFailsIfAnyFileFails) {
  const fs::path good = WriteScenario("good.yaml", MinimalScenario());
  const fs::path bad = WriteScenario("bad.yaml", MinimalScenario("[0.0, 0.6]"));
  const CliResult result = Run("validate " + Quote(bad.string()) + " " + Quote(good.string()));
  EXPECT_EQ(result.exit_code, 1);
  // Every file is reported, including those after a failure.
  EXPECT_NE(result.out.find("ok: " + good.string()), std::string::npos) << result.out;
  EXPECT_NE(result.err.find("bad.yaml:"), std::string::npos) << result.err;
}

TEST_F(CliTest, ValidateMissingFileFails) {
  const CliResult result = Run("validate " + Quote((dir_ / "nope.yaml").string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("nope.yaml"), std::string::npos) << result.err;
}

TEST_F(CliTest, RunBadScenarioWritesNothing) {
  const fs::path bad = WriteScenario("bad.yaml", MinimalScenario("[-1.0, 0.6]"));
  const fs::path out = dir_ / "out";
  const CliResult result = Run("run " + Quote(bad.string()) + " --out " + Quote(out.string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_EQ(result.err.rfind("error: ", 0), 0u) << result.err;
  EXPECT_NE(result.err.find("bad.yaml:"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliTest, RunOpenFieldReachesAndWritesFourFiles) {
  const fs::path out = dir_ / "out";
  const CliResult result =
      Run("run " + Quote(OpenField().string()) + " --out " + Quote(out.string()));
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_NE(result.out.find("outcome:        reached"), std::string::npos) << result.out;
  for (const char* name : kOutputFiles) {
    const fs::path file = out / name;
    ASSERT_TRUE(fs::exists(file)) << file;
    EXPECT_GT(fs::file_size(file), 0u) << file;
    EXPECT_NE(result.out.find(file.string()), std::string::npos) << "summary omits " << file;
  }
}

// The README's first command: `run` with no scenario runs the built-in Figure 12 scene.
TEST_F(CliTest, RunWithoutScenarioRunsTheBuiltInDefault) {
  const fs::path out = dir_ / "default";
  const CliResult result = Run("run --out " + Quote(out.string()));
  EXPECT_EQ(result.exit_code, 0) << result.out << result.err;
  EXPECT_NE(result.out.find("figure12 [<built-in default>]"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("outcome:        reached"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("collisions:     0"), std::string::npos) << result.out;
  // Figure 12 has moving obstacles: the summary says how near they came (issue 11).
  EXPECT_NE(result.out.find("moving:         closest "), std::string::npos) << result.out;
  for (const char* name : kOutputFiles) EXPECT_TRUE(fs::exists(out / name)) << name;
}

TEST_F(CliTest, RunSeedOverrideIsDeterministic) {
  const fs::path scenario = WriteScenario("s.yaml", MinimalScenario());
  const fs::path out_a = dir_ / "a";
  const fs::path out_b = dir_ / "b";
  const CliResult a =
      Run("run " + Quote(scenario.string()) + " --seed 7 --out " + Quote(out_a.string()));
  const CliResult b =
      Run("run " + Quote(scenario.string()) + " --seed 7 --out " + Quote(out_b.string()));
  ASSERT_NE(a.exit_code, 1) << a.err;
  EXPECT_EQ(a.exit_code, b.exit_code);
  EXPECT_NE(a.out.find("(seed 7)"), std::string::npos) << a.out;
  const std::string trace_a = ReadFile(out_a / "trace.csv");
  EXPECT_FALSE(trace_a.empty());
  EXPECT_EQ(trace_a, ReadFile(out_b / "trace.csv"));
}

TEST_F(CliTest, RunTimeoutExitsTwoAndStillWrites) {
  // 0.5 s of simulated time cannot cover 3 m at the default 0.2 m/s.
  const fs::path scenario = WriteScenario("short.yaml", MinimalScenario("[0.2, 0.6]", 0.5));
  const fs::path out = dir_ / "out";
  const CliResult result = Run("run " + Quote(scenario.string()) + " --out " + Quote(out.string()));
  EXPECT_EQ(result.exit_code, 2) << result.out << result.err;
  EXPECT_NE(result.out.find("outcome:        timeout"), std::string::npos) << result.out;
  EXPECT_TRUE(fs::exists(out / "result.json"));
}

TEST_F(CliTest, RunQuietPrintsNothing) {
  const fs::path out = dir_ / "out";
  const CliResult result = Run("run " + Quote(WriteScenario("s.yaml", MinimalScenario()).string()) +
                               " --quiet --out " + Quote(out.string()));
  EXPECT_NE(result.exit_code, 1) << result.err;
  EXPECT_EQ(result.out, "");
  EXPECT_TRUE(fs::exists(out / "trace.csv"));
}

TEST_F(CliTest, RunBadSeedFails) {
  const fs::path out = dir_ / "out";
  const CliResult result = Run("run --seed abc --out " + Quote(out.string()));
  EXPECT_NE(result.exit_code, 0);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliTest, RunUnknownPlannerFails) {
  const fs::path out = dir_ / "out";
  const CliResult result = Run("run --planner no_such_planner --out " + Quote(out.string()));
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("no_such_planner"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliTest, ListShowsPlannersMotionModelsAndMapLoaders) {
  const CliResult result = Run("list");
  EXPECT_EQ(result.exit_code, 0) << result.err;
  for (const char* word : {"mcsb", "static", "movingai", "ros"}) {
    EXPECT_NE(result.out.find(word), std::string::npos) << word << " missing from\n" << result.out;
  }
}

TEST_F(CliTest, VersionAndHelp) {
  const CliResult version = Run("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_EQ(version.out.rfind("centibug ", 0), 0u) << version.out;
  const CliResult help = Run("run --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--planner"), std::string::npos) << help.out;
  const CliResult none = Run("");
  EXPECT_NE(none.exit_code, 0);
}

}  // namespace
