// The suite's `variants:` axis: deep-merge semantics, errors at the variant's file:line:field,
// the `variant` column and run order, shards and merges, and the per-variant summary.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "centibug/bench.h"
#include "centibug/errors.h"
#include "centibug/scenario.h"

namespace centibug::bench {
namespace {

const std::string kSourceDir = CENTIBUG_SOURCE_DIR;

Suite Parse(const std::string& text) {
  LoadOptions options;
  if (const char* data = std::getenv("CENTIBUG_DATA")) options.data_dir = data;
  return ParseSuite(text, "s.yaml", kSourceDir + "/suites", options);
}

std::size_t Column(const std::string& name) {
  const auto& columns = CsvColumns();
  const auto it = std::find(columns.begin(), columns.end(), name);
  EXPECT_NE(it, columns.end()) << name;
  return static_cast<std::size_t>(it - columns.begin());
}

TEST(BenchVariants, DeepMergeMergesMapsAndReplacesScalarsAndLists) {
  BenchCase bench_case;
  bench_case.name = "c";
  bench_case.source = "c.yaml";
  bench_case.yaml =
      "name: c  # a comment\n"
      "world:\n  obstacles:\n    - {type: circle, center: [2, 0], radius: 0.3}\n"
      "    - {type: circle, center: [3, 1], radius: 0.2}\n"
      "robot: {rakes: 3, speed: 0.2}\n"
      "sensor: {range_max: 4, noise_stddev: 0}\n"
      "task: {start: {x: 0, y: 0}, goal: [5, 0]}\n";
  Variant none;
  EXPECT_EQ(VariantYaml(bench_case, none), bench_case.yaml);  // byte for byte: default runs

  Variant variant;
  variant.name = "v";
  variant.overrides =
      "{sensor: {noise_stddev: 0.01, fov_deg: 180}, robot: {rakes: 5},"
      " world: {obstacles: [{type: circle, center: [4, 4], radius: 0.1}]},"
      " description: \"7\"}";
  const YAML::Node merged = YAML::Load(VariantYaml(bench_case, variant));
  EXPECT_EQ(merged["name"].as<std::string>(), "c");
  // Maps merge key by key: the case's other keys stay.
  EXPECT_EQ(merged["sensor"]["range_max"].as<double>(), 4.0);
  EXPECT_EQ(merged["sensor"]["noise_stddev"].as<double>(), 0.01);
  EXPECT_EQ(merged["sensor"]["fov_deg"].as<double>(), 180.0);  // a new key is added
  EXPECT_EQ(merged["robot"]["rakes"].as<int>(), 5);
  EXPECT_EQ(merged["robot"]["speed"].as<double>(), 0.2);
  // Lists are replaced, not appended to.
  ASSERT_EQ(merged["world"]["obstacles"].size(), 1u);
  EXPECT_EQ(merged["world"]["obstacles"][0]["center"][0].as<double>(), 4.0);
  EXPECT_EQ(merged["task"]["goal"][0].as<double>(), 5.0);
  // Top-level keys keep the case's order, new ones come last.
  std::vector<std::string> keys;
  for (auto it = merged.begin(); it != merged.end(); ++it) keys.push_back(it->first.Scalar());
  EXPECT_EQ(keys, (std::vector<std::string>{"name", "world", "robot", "sensor", "task",
                                            "description"}));
  // The merge reads as the scenario it should be, and a quoted "7" stays a string.
  const ScenarioDef def = ParseScenario(VariantYaml(bench_case, variant), "m.yaml", ".");
  EXPECT_EQ(def.robot.rakes, 5);
  EXPECT_EQ(def.sensor.noise_stddev, 0.01);
  EXPECT_EQ(def.description, "7");

  // A map replaced by a scalar is replaced whole (and then refused by the scenario reader).
  variant.overrides = "{sensor: 5}";
  EXPECT_EQ(YAML::Load(VariantYaml(bench_case, variant))["sensor"].as<int>(), 5);
}

struct BadVariant {
  std::string variants;  // the text after "variants:\n"
  int line;
  std::string field;
  std::string message_part;
};

std::string ManyVariants(int count) {
  std::string text;
  for (int i = 0; i < count; ++i) text += "  - {name: v" + std::to_string(i) + "}\n";
  return text;
}

TEST(BenchVariants, ErrorsNameTheVariantsLineAndField) {
  // Lines 1-4 are the head; the variants list starts on line 5.
  const std::string head =
      "name: t\nplanners: [mcsb]\nscenarios: [../scenarios/small_maze.yaml, "
      "../scenarios/u_trap.yaml]\nvariants:\n";
  const std::vector<BadVariant> cases = {
      {"  - {name: clean}\n  - {name: bad, sensor: {noise_stddev: -1}}\n", 6,
       "variants[1].sensor.noise_stddev", "must be in"},
      {"  - name: clean\n  - name: typo\n    sensor:\n      noise_stdev: 0.1\n", 8,
       "variants[1].sensor.noise_stdev", "unknown key"},
      {"  - {name: clean}\n  - {name: top, sensr: {noise_stddev: 0.1}}\n", 6, "variants[1].sensr",
       "unknown key"},
      // Quoted: a string, not a number, as in a scenario file.
      {"  - {name: quoted, sensor: {noise_stddev: \"0.1\"}}\n", 5,
       "variants[0].sensor.noise_stddev", "expected a number"},
      {"  - {name: rakes, robot: {rakes: 0}}\n", 5, "variants[0].robot.rakes", ""},
      // A clash with one case: the error names the case and its field.
      // (The error's path, task.start, is not in the variant: reported at the variant.)
      {"  - {name: clean}\n  - name: long\n    robot:\n      rakes: 150\n", 6, "variants[1]",
       "with case 'small_maze' (" + kSourceDir + "/scenarios/small_maze.yaml): task.start: "},
      {"  - {name: a}\n  - {name: a}\n", 6, "variants[1].name", "duplicate variant name"},
      {"  - {name: \"a b\"}\n", 5, "variants[0].name", "letters, digits"},
      {"  - {sensor: {noise_stddev: 0.1}}\n", 5, "variants[0].name",
       "missing required key 'name'"},
      {"  - clean\n", 5, "variants[0]", "expected a mapping"},
      {"  - {name: p, planner: {type: bug2}}\n", 5, "variants[0].planner", "planners:"},
      {"  - {name: s, sim: {seed: 4}}\n", 5, "variants[0].sim.seed", "seeds:"},
      {"  []\n", 5, "variants", "at least one variant"},
      {ManyVariants(1001), 5, "variants", "at most 1000 variants, got 1001"},
  };
  for (const BadVariant& bad : cases) {
    try {
      Parse(head + bad.variants);
      ADD_FAILURE() << "accepted:\n" << bad.variants;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "s.yaml") << e.what();
      EXPECT_EQ(e.line(), bad.line) << e.what();
      EXPECT_EQ(e.field(), bad.field) << e.what();
      EXPECT_NE(e.message().find(bad.message_part), std::string::npos) << e.what();
    }
  }
  // The value error names the case it was found on.
  try {
    Parse(head + "  - {name: bad, sensor: {noise_stddev: -1}}\n");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("on case 'small_maze'"), std::string::npos) << e.what();
  }
}

// 2 cases x 3 variants x 2 planners x 2 seeds = 24 runs, short ones.
Suite VariantSuite() {
  return Parse(
      "name: vt\n"
      "scenarios: [../scenarios/open_field.yaml, ../scenarios/wide_gap.yaml]\n"
      "variants:\n"
      "  - {name: clean}\n"
      "  - {name: noisy, sensor: {noise_stddev: 0.02}}\n"
      "  - {name: short_chain, robot: {rakes: 3}}\n"
      "planners: [mcsb, dwa]\nseeds: [1, 2]\nlimits: {max_time_s: 40}\n");
}

RunTable RunVariants(const Suite& suite, int jobs, int shard_k = 1, int shard_n = 1) {
  RunnerOptions options;
  options.jobs = jobs;
  options.git_revision = "test";
  RunTable table;
  table.header = CsvColumns();
  table.rows = RunSuite(suite, PlanRuns(suite, shard_k, shard_n), options);
  return table;
}

std::string WithoutWallClock(RunTable table) {
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    if (!IsWallClockColumn(table.header[c])) continue;
    for (CsvRow& row : table.rows) row[c] = "";
  }
  return FormatCsv(table);
}

TEST(BenchVariants, RunOrderIsCasesVariantsPlannersSeeds) {
  const Suite suite = VariantSuite();
  ASSERT_EQ(suite.variants.size(), 3u);
  const std::vector<RunSpec> runs = PlanRuns(suite);
  ASSERT_EQ(runs.size(), 24u);
  for (const RunSpec& run : runs) {
    // index = ((case x 3 + variant) x 2 + planner) x 2 + seed position
    const std::size_t seed_position = run.seed - 1;
    EXPECT_EQ(run.index,
              ((run.case_index * 3 + run.variant_index) * 2 + run.planner_index) * 2 + seed_position);
    EXPECT_EQ(run.total, 24u);
  }
  const RunTable table = RunVariants(suite, 2);
  ASSERT_EQ(table.rows.size(), 24u);
  const std::vector<std::string> expected_variants = {"clean", "noisy", "short_chain"};
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const CsvRow& row = table.rows[i];
    EXPECT_EQ(row[Column("run")], std::to_string(i));
    EXPECT_EQ(row[Column("scenario")], i < 12 ? "open_field" : "wide_gap");
    EXPECT_EQ(row[Column("variant")], expected_variants[i / 4 % 3]);
    EXPECT_EQ(row[Column("planner")], i / 2 % 2 == 0 ? "mcsb" : "dwa");
    EXPECT_EQ(row[Column("seed")], std::to_string(i % 2 + 1));
    EXPECT_NE(row[Column("outcome")], "error") << row[Column("reason")];
  }
  // The variant reaches the run (wide_gap, runs 12-23): without noise both seeds give the
  // same trace; noise makes DWA's two seeds differ (it scores its motions on the ranges
  // themselves) and changes its clean trace. MCSB's noise margins can leave every decision,
  // and so its trace, as it was without noise (they do here).
  const std::size_t hash = Column("trace_hash");
  EXPECT_EQ(table.rows[12][hash], table.rows[13][hash]);  // clean MCSB, seeds 1 and 2
  EXPECT_EQ(table.rows[14][hash], table.rows[15][hash]);  // clean DWA, seeds 1 and 2
  EXPECT_NE(table.rows[18][hash], table.rows[19][hash]);  // noisy DWA, seeds 1 and 2
  EXPECT_TRUE(table.rows[14][hash] != table.rows[18][hash] ||
              table.rows[15][hash] != table.rows[19][hash]);
  EXPECT_NE(table.rows[12][hash], table.rows[20][hash]);  // clean vs short chain

  // A suite without variants: one "default" variant, the same runs as the clean variant.
  const Suite plain = Parse(
      "name: vt\nscenarios: [../scenarios/open_field.yaml, ../scenarios/wide_gap.yaml]\n"
      "planners: [mcsb, dwa]\nseeds: [1, 2]\nlimits: {max_time_s: 40}\n");
  ASSERT_EQ(plain.variants.size(), 1u);
  EXPECT_EQ(plain.variants[0].name, "default");
  const RunTable default_table = RunVariants(plain, 1);
  ASSERT_EQ(default_table.rows.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    const CsvRow& row = default_table.rows[i];
    EXPECT_EQ(row[Column("variant")], "default");
    EXPECT_EQ(row[hash], table.rows[(i / 4) * 12 + i % 4][hash]) << i;
  }
}

TEST(BenchVariants, ShardsMergeBackAndKeysIncludeTheVariant) {
  const Suite suite = VariantSuite();
  const RunTable whole = RunVariants(suite, 2);
  std::vector<RunTable> shards;
  std::vector<std::string> names;
  for (int k : {2, 4, 1, 3}) {  // 4 shards: each holds runs of several variants
    shards.push_back(ParseCsv(FormatCsv(RunVariants(suite, 1, k, 4)), "s" + std::to_string(k)));
    names.push_back("s" + std::to_string(k));
  }
  const RunTable merged = MergeTables(shards, names);
  EXPECT_EQ(WithoutWallClock(merged), WithoutWallClock(whole));
  // Two rows that differ only in the variant are two runs; the same variant twice is not.
  RunTable twice = shards[0];
  twice.rows[1] = twice.rows[0];
  twice.rows[1][Column("run")] = "23";
  try {
    MergeTables({twice}, {"twice"});
    ADD_FAILURE() << "a duplicated run was merged";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("duplicate run"), std::string::npos) << e.what();
  }
}

TEST(BenchVariants, SummaryHasAPlannerByVariantTableOnlyWithVariants) {
  RunTable table;
  table.header = CsvColumns();
  auto row = [&](const std::string& variant, const std::string& planner,
                 const std::string& outcome, const std::string& ratio) {
    CsvRow r(table.header.size());
    r[Column("run")] = std::to_string(table.rows.size());
    r[Column("planner")] = planner;
    r[Column("family")] = "canonical";
    r[Column("scenario")] = "s" + std::to_string(table.rows.size() % 2);
    r[Column("variant")] = variant;
    r[Column("seed")] = "1";
    r[Column("outcome")] = outcome;
    r[Column("path_ratio")] = ratio;
    r[Column("optimal_m")] = "3";
    r[Column("collisions")] = outcome == "collision" ? "1" : "0";
    table.rows.push_back(r);
  };
  row("clean", "a", "reached", "1.2");
  row("clean", "a", "reached", "1.4");
  row("noisy", "a", "reached", "1.5");
  row("noisy", "a", "unreachable", "");
  row("clean", "b", "reached", "2");
  row("clean", "b", "timeout", "");
  row("noisy", "b", "error", "");
  row("noisy", "b", "collision", "");
  const std::string md = SummaryMarkdown("s", table, {});
  ASSERT_NE(md.find("## Per planner and variant"), std::string::npos) << md;
  EXPECT_NE(md.find("first variant (`clean`)"), std::string::npos) << md;
  // runs, success %, delta, collision %, delta, wrong unreachable, delta, stuck, timeout,
  // error, median ratio, delta.
  EXPECT_NE(md.find("| a / clean | 2 | 100.0 | base | 0.0 | base | 0 | base | 0 | 0 | 0 | "
                    "1.300 | base |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| a / noisy | 2 | 50.0 | -50.0 | 0.0 | +0.0 | 1 | +1 | 0 | 0 | 0 | 1.500 | "
                    "+0.200 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| b / noisy | 2 | 0.0 | -50.0 | 50.0 | +50.0 | 0 | +0 | 0 | 0 | 1 | - | - |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| a | 100.0 | 50.0 | 75.0 |"), std::string::npos) << md;  // by variant
  // The existing tables stay; the outcome table counts the error.
  EXPECT_NE(md.find("## Per planner\n"), std::string::npos);
  EXPECT_NE(md.find("| b | 1 | 0 | 0 | 1 | 1 | 1 | 0 |"), std::string::npos) << md;
  // Head to head keys on scenario, variant and seed: (s0, clean) and (s1, clean) both
  // reached by a and b? s0 clean: a 1.2, b 2; s1 clean: a 1.4, b timeout.
  EXPECT_NE(md.find("(scenario, variant and seed) every planner reached, per family: "
                    "canonical: 1."),
            std::string::npos)
      << md;

  // One variant only: no per-variant tables.
  for (CsvRow& r : table.rows) r[Column("variant")] = "default";
  const std::string plain = SummaryMarkdown("s", table, {});
  EXPECT_EQ(plain.find("variant"), std::string::npos) << plain;
}

}  // namespace
}  // namespace centibug::bench
