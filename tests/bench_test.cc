// The batch benchmarks: suite validation, generators, shards and merges, determinism of the
// runner across job counts.
#include "centibug/bench.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "centibug/errors.h"
#include "centibug/scenario.h"
#include "centibug/world.h"

namespace centibug::bench {
namespace {

const std::string kSourceDir = CENTIBUG_SOURCE_DIR;

LoadOptions DataOptions() {
  LoadOptions options;
  if (const char* data = std::getenv("CENTIBUG_DATA")) options.data_dir = data;
  return options;
}

Suite Parse(const std::string& text) {
  return ParseSuite(text, "s.yaml", kSourceDir + "/suites", DataOptions());
}

struct BadSuite {
  std::string text;
  int line;
  std::string field;
  std::string message_part;
};

TEST(BenchSuite, ErrorsNameFileLineAndField) {
  const std::string head = "name: t\nplanners: all\n";
  const std::vector<BadSuite> cases = {
      {head + "scenarioz: []\n", 3, "scenarioz", "unknown key"},
      {head + "generators:\n  - {type: rects, count: x}\n", 4, "generators[0].count", "integer"},
      {head + "generators:\n  - {type: blobs, count: 1}\n", 4, "generators[0].type",
       "unknown generator"},
      {head + "generators:\n  - {type: rects, count: 1, params: {density: 0.9}}\n", 4,
       "generators[0].params.density", "must be in"},
      {head + "generators:\n  - {type: mazes, count: 1, params: {cols: 2.5}}\n", 4,
       "generators[0].params.cols", "integer"},
      {head + "generators:\n  - {type: rects, count: 1, colour: red}\n", 4, "generators[0].colour",
       "unknown key"},
      // Parameter pairs are checked together, at `params`: a min above its max (given or
      // default) is an error, not a silently widened or reversed range.
      {head + "generators:\n  - {type: rects, count: 1, params: {min_size: 5, max_size: 1}}\n", 4,
       "generators[0].params", "'min_size' (5) must be <= 'max_size' (1)"},
      {head + "generators:\n  - {type: rects, count: 1, params: {min_size: 5}}\n", 4,
       "generators[0].params", "'max_size' (1.5 (default))"},
      {head + "generators:\n  - {type: indoor, count: 1, params: {min_room: 5, max_room: 3}}\n", 4,
       "generators[0].params", "'min_room' (5) must be <= 'max_room' (3)"},
      {head + "generators:\n  - {type: traps, count: 1, params: {min_depth: 3, max_depth: 2}}\n", 4,
       "generators[0].params", "'min_depth' (3) must be <= 'max_depth' (2)"},
      {head + "generators:\n  - {type: traps, count: 1, params: {max_width: 0.9}}\n", 4,
       "generators[0].params", "'min_width' (1 (default)) must be <= 'max_width' (0.9)"},
      {"name: t\nplanners:\n  - {type: astar}\ngenerators: [{type: rects, count: 1}]\n", 3,
       "planners[0].type", "unknown planner"},
      {"name: t\nplanners:\n  - mcsb\n  - mcsb\ngenerators: [{type: rects, count: 1}]\n", 4,
       "planners[1]", "duplicate planner name"},
      {"name: t\nplanners:\n  - mcsb\n  - all\ngenerators: [{type: rects, count: 1}]\n", 4,
       "planners[1]", "duplicate planner name 'mcsb'"},
      {"name: t\nplanners:\n  - {type: mcsb, params: {margn: 1}}\n"
       "generators: [{type: rects, count: 1}]\n",
       3, "planners[0].params.margn", "unknown parameter"},
      {"name: t\nplanners: some\ngenerators: [{type: rects, count: 1}]\n", 2, "planners",
       "expected 'all'"},
      {head + "limits: {max_time_s: -1}\ngenerators: [{type: rects, count: 1}]\n", 3,
       "limits.max_time_s", ""},
      {head + "seeds: [1, 1]\ngenerators: [{type: rects, count: 1}]\n", 3, "seeds[1]",
       "duplicate seed"},
      {head + "scenarios:\n  - ../scenarios/nothing_*.yaml\n", 4, "scenarios[0]",
       "no file matches"},
      {head + "movingai:\n  - {map: movingai/maps/room-32-32-4.map, rows: 2}\n", 4,
       "movingai[0].cell_size", "missing required key"},
      {head + "movingai:\n  - {map: movingai/maps/room-32-32-4.map, cell_size: 0.2, rows: 2,\n"
              "     robot: {rakez: 3}}\n",
       5, "movingai[0].robot.rakez", "unknown key"},
      {"planners: all\n", 0, "", "no scenarios"},
      {head + "seeds: {first: 1, count: 0}\ngenerators: [{type: rects, count: 1}]\n", 3,
       "seeds.count", ""},
      {head + "seeds: {first: 1, size: 3}\ngenerators: [{type: rects, count: 1}]\n", 3,
       "seeds.size", "unknown key"},
      {head + "seeds: {first: 18446744073709551615, count: 2}\n"
              "generators: [{type: rects, count: 1}]\n",
       3, "seeds", "largest seed"},
  };
  for (const BadSuite& bad : cases) {
    try {
      Parse(bad.text);
      ADD_FAILURE() << "accepted:\n" << bad.text;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "s.yaml") << bad.text;
      if (bad.line > 0) {
        EXPECT_EQ(e.line(), bad.line) << e.what();
      }
      EXPECT_EQ(e.field(), bad.field) << e.what();
      EXPECT_NE(e.message().find(bad.message_part), std::string::npos) << e.what();
    }
  }
}

TEST(BenchSuite, ScenarioFileErrorsNameTheScenarioFile) {
  try {
    Parse("planners: all\nscenarios: [../scenarios/invalid/start_in_obstacle.yaml]\n");
    ADD_FAILURE() << "accepted an invalid scenario";
  } catch (const InputError& e) {
    EXPECT_NE(e.file().find("start_in_obstacle.yaml"), std::string::npos) << e.what();
    EXPECT_EQ(e.field(), "task.start") << e.what();
  }
}

TEST(BenchSuite, ExpandsGlobsPlannersAndSeeds) {
  const Suite suite = Parse(
      "name: t\nscenarios: [../scenarios/moving_*.yaml]\n"
      "planners:\n  - mcsb\n  - {name: mcsb_far, type: mcsb, params: {goal_step: 3}}\n"
      "seeds: [4, 5]\n");
  EXPECT_GE(suite.cases.size(), 6u);
  std::set<std::string> names;
  for (const BenchCase& c : suite.cases) {
    EXPECT_EQ(c.family, "canonical");
    EXPECT_EQ(c.name.rfind("moving_", 0), 0u) << c.name;
    names.insert(c.name);
  }
  EXPECT_EQ(names.size(), suite.cases.size());
  ASSERT_EQ(suite.planners.size(), 2u);
  EXPECT_EQ(suite.planners[1].name, "mcsb_far");
  EXPECT_EQ(suite.planners[1].params.at("goal_step"), 3.0);
  EXPECT_EQ(suite.seeds, (std::vector<std::uint64_t>{4, 5}));
  const Suite ranged = Parse(
      "planners: [mcsb]\nseeds: {first: 7, count: 3}\ngenerators: [{type: traps, count: 1}]\n");
  EXPECT_EQ(ranged.seeds, (std::vector<std::uint64_t>{7, 8, 9}));

  const Suite all = Parse("planners: all\ngenerators: [{type: traps, count: 2}]\n");
  std::vector<std::string> planners;  // every built-in planner but the calibration baselines
  for (const PlannerInfo& info : PlannerRegistry()) {
    if (!info.calibration) planners.push_back(info.name);
  }
  ASSERT_EQ(all.planners.size(), planners.size());
  for (std::size_t i = 0; i < planners.size(); ++i) EXPECT_EQ(all.planners[i].name, planners[i]);
  EXPECT_EQ(all.cases.size(), 2u);
  // `all` as a list item, with the baselines named next to it.
  const Suite with_baselines =
      Parse("planners: [all, straight, still]\ngenerators: [{type: traps, count: 1}]\n");
  ASSERT_EQ(with_baselines.planners.size(), planners.size() + 2);
  EXPECT_EQ(with_baselines.planners[planners.size()].name, "straight");
  EXPECT_EQ(with_baselines.planners.back().name, "still");
}

TEST(BenchGenerators, SameSeedSameYamlAndEveryCaseValid) {
  for (const GeneratorInfo& info : Generators()) {
    std::set<std::string> distinct;
    for (int i = 0; i < 4; ++i) {
      const std::string a = GenerateCase(info, 7, i, {});
      EXPECT_EQ(a, GenerateCase(info, 7, i, {})) << info.family;
      distinct.insert(a);
      const ScenarioDef def = ParseScenario(a, info.family, ".", {});  // throws if invalid
      EXPECT_EQ(def.name, info.family + "-7-" + std::to_string(i));
      // No sim.max_time of their own: the default 600 s caps their runs (suites/*.yaml say so).
      EXPECT_EQ(def.sim.max_time, 600.0) << info.family;
      const World world = BuildWorld(def);
      EXPECT_FALSE(world.ContainsPoint(def.goal, 0.0)) << info.family << " " << i;
      EXPECT_FALSE(world.ContainsPoint(def.start.position, 0.0)) << info.family << " " << i;
      EXPECT_GT(world.static_count(), 0u);
    }
    EXPECT_EQ(distinct.size(), 4u) << info.family << ": cases should differ";
    EXPECT_NE(GenerateCase(info, 7, 0, {}), GenerateCase(info, 8, 0, {})) << info.family;
  }
}

TEST(BenchGenerators, ParametersAreChecked) {
  const GeneratorInfo* mazes = FindGenerator("mazes");
  ASSERT_NE(mazes, nullptr);
  EXPECT_THROW(GenerateCase(*mazes, 1, 0, {{"colz", 3}}), std::invalid_argument);
  EXPECT_THROW(GenerateCase(*mazes, 1, 0, {{"cols", 1000}}), std::invalid_argument);
  const std::string small = GenerateCase(*mazes, 1, 0, {{"cols", 3}, {"rows", 2}});
  EXPECT_NE(small, GenerateCase(*mazes, 1, 0, {}));
  EXPECT_NE(small.find("3 x 2 cells"), std::string::npos);

  const GeneratorInfo* traps = FindGenerator("traps");
  ASSERT_NE(traps, nullptr);
  EXPECT_THROW(GenerateCase(*traps, 1, 0, {{"min_depth", 3}, {"max_depth", 2}}),
               std::invalid_argument);
  EXPECT_THROW(GenerateCase(*traps, 1, 0, {{"min_width", 3}}), std::invalid_argument);
  // A min above the max's default is fine with a max to match; equal bounds are a point.
  const auto deep = ResolveGeneratorParams(*traps, {{"min_depth", 3}, {"max_depth", 4}});
  EXPECT_EQ(deep.at("min_depth"), 3.0);
  EXPECT_EQ(deep.at("max_depth"), 4.0);
  EXPECT_NO_THROW(GenerateCase(*traps, 1, 0, {{"min_width", 1.5}, {"max_width", 1.5}}));
  const Suite suite = Parse(
      "planners: [mcsb]\ngenerators:\n  - {type: traps, count: 1, params: {min_depth: 3, "
      "max_depth: 4}}\n");
  EXPECT_EQ(suite.cases.size(), 1u);
}

TEST(BenchMovingAi, SampledRowsAndSkippedRowsAreCounted) {
  ASSERT_NE(std::getenv("CENTIBUG_DATA"), nullptr) << "CENTIBUG_DATA must name the shared data";
  const Suite suite = Parse(
      "planners: [mcsb]\nmovingai:\n"
      "  - {map: movingai/maps/room-32-32-4.map, cell_size: 0.2, rows: 6, max_bucket: 5}\n");
  ASSERT_EQ(suite.cases.size() + suite.skipped.size(), 6u);
  for (const BenchCase& c : suite.cases) {
    EXPECT_EQ(c.family, "movingai");
    ASSERT_TRUE(c.octile_m.has_value());
    EXPECT_GT(*c.octile_m, 0.0);
    EXPECT_NE(c.yaml.find("data:movingai/maps/room-32-32-4.map"), std::string::npos);
    EXPECT_EQ(ParseScenario(c.yaml, c.source, c.base_dir, DataOptions()).sim.max_time, 600.0);
  }
  // Deterministic sampling: the same rows again.
  const Suite again = Parse(
      "planners: [mcsb]\nmovingai:\n"
      "  - {map: movingai/maps/room-32-32-4.map, cell_size: 0.2, rows: 6, max_bucket: 5}\n");
  ASSERT_EQ(again.cases.size(), suite.cases.size());
  for (std::size_t i = 0; i < suite.cases.size(); ++i) {
    EXPECT_EQ(again.cases[i].yaml, suite.cases[i].yaml);
  }
  // A chain far too long for 0.6 m rooms at the given cell size: rows are skipped, with a
  // reason, not dropped.
  const Suite tight = Parse(
      "planners: [mcsb]\nmovingai:\n"
      "  - {map: movingai/maps/room-32-32-4.map, cell_size: 0.1, rows: 5, robot: {rakes: 20}}\n");
  EXPECT_EQ(tight.cases.size() + tight.skipped.size(), 5u);
  ASSERT_FALSE(tight.skipped.empty());
  EXPECT_NE(tight.skipped[0].source.find("room-32-32-4-random-1.scen:"), std::string::npos);
  EXPECT_NE(tight.skipped[0].reason.find("heading"), std::string::npos);
}

// A movingai entry on the published empty-16-16 map with a .scen file of our own.
Suite ParseWithScen(const std::string& scen_text, const std::string& extra = "") {
  const std::string path = ::testing::TempDir() + "bench_test_own.scen";
  std::ofstream(path) << scen_text;
  return Parse(
      "planners: [mcsb]\nmovingai:\n"
      "  - {map: movingai/maps/empty-16-16.map, scen: \"" +
      path + "\", cell_size: 0.5, rows: 3" + extra + "}\n");
}

TEST(BenchMovingAi, ScenFilesGoThroughTheOneStrictReader) {
  ASSERT_NE(std::getenv("CENTIBUG_DATA"), nullptr) << "CENTIBUG_DATA must name the shared data";
  const std::string good = "2\tempty-16-16.map\t16\t16\t2\t8\t13\t8\t11\n";
  const Suite ok = ParseWithScen("version 1\n" + good);
  ASSERT_EQ(ok.cases.size(), 1u);
  EXPECT_NEAR(*ok.cases[0].octile_m, 5.5, 1e-12);
  struct Bad {
    std::string text;
    int line;
    std::string field;
  };
  // Errors in the .scen name the .scen file, its line and the column.
  const std::vector<Bad> bad_files = {
      {"version 2\n" + good, 1, "version"},
      {"version 1\n2\tempty-16-16.map\t16\t16\t2\t8\t13\t8\tnan\n", 2, "optimal_length"},
      {"version 1\n2\tempty-16-16.map\t16\t16\t2\t8\t13\t8\tinf\n", 2, "optimal_length"},
      {"version 1\n" + good + "2\tempty-16-16.map\t16\t16\t2\t8\t13\t8\t-3\n", 3, "optimal_length"},
      {"version 1\n2\tempty-32-32.map\t16\t16\t2\t8\t13\t8\t11\n", 2, "map"},
      {"version 1\n2\tempty-16-16.map\t32\t32\t2\t8\t13\t8\t11\n", 2, "width"},
  };
  for (const Bad& bad : bad_files) {
    try {
      ParseWithScen(bad.text);
      ADD_FAILURE() << "accepted:\n" << bad.text;
    } catch (const InputError& e) {
      EXPECT_NE(e.file().find("bench_test_own.scen"), std::string::npos) << e.what();
      EXPECT_EQ(e.line(), bad.line) << e.what();
      EXPECT_EQ(e.field(), bad.field) << e.what();
    }
  }
  // An entry that yields no case at all fails at the suite entry (line 3 of the suite).
  const std::vector<std::pair<std::string, std::string>> empty = {
      {"version 1\n", ""},
      {"version 1\n" + good, ", max_bucket: 1"},
  };
  for (const auto& [text, extra] : empty) {
    try {
      ParseWithScen(text, extra);
      ADD_FAILURE() << "accepted an entry without cases:\n" << text << extra;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "s.yaml") << e.what();
      EXPECT_EQ(e.line(), 3) << e.what();
      EXPECT_EQ(e.field(), "movingai[0]") << e.what();
      EXPECT_NE(e.message().find(extra.empty() ? "no rows" : "max_bucket 1"), std::string::npos)
          << e.what();
    }
  }
  // Every sampled row skipped (start cell blocked) is no case either.
  try {
    Parse(
        "planners: [mcsb]\nmovingai:\n"
        "  - {map: movingai/maps/room-32-32-4.map, cell_size: 0.05, rows: 2, "
        "robot: {rakes: 40}}\n");
    ADD_FAILURE() << "accepted an entry whose rows were all skipped";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "movingai[0]") << e.what();
    EXPECT_NE(e.message().find("all 2 sampled rows were skipped"), std::string::npos) << e.what();
  }
}

// Without `scen`, the .scen file is found under the random-1 name of ../shared/data or under
// MovingAI's own name <map>.map.scen, in <maps>/../scen/ or beside the map.
TEST(BenchMovingAi, FindsScenFilesUnderMovingAisOwnName) {
  namespace fs = std::filesystem;
  const fs::path data = fs::path(::testing::TempDir()) / "bench_test_scen_names";
  fs::remove_all(data);
  fs::create_directories(data / "maps");
  fs::create_directories(data / "scen");
  std::ofstream map(data / "maps/open-16-16.map");
  map << "type octile\nheight 16\nwidth 16\nmap\n";
  for (int row = 0; row < 16; ++row) map << std::string(16, '.') << "\n";
  map.close();
  const std::string scen = "version 1\n2\topen-16-16.map\t16\t16\t2\t8\t13\t8\t11\n";
  LoadOptions options;
  options.data_dir = data.string();
  const auto parse = [&] {
    return ParseSuite(
        "planners: [mcsb]\nmovingai:\n  - {map: maps/open-16-16.map, cell_size: 0.5, rows: 1}\n",
        "s.yaml", kSourceDir + "/suites", options);
  };
  // None there: the error names every place it looked.
  try {
    parse();
    ADD_FAILURE() << "accepted a map without a .scen file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "movingai[0].map") << e.what();
    EXPECT_NE(e.message().find("open-16-16-random-1.scen"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("open-16-16.map.scen"), std::string::npos) << e.what();
  }
  // Beside the map, then in scen/ (which wins), then the random-1 name (which wins over both).
  const std::vector<std::pair<fs::path, std::string>> steps = {
      {data / "maps/open-16-16.map.scen", "open-16-16.map.scen"},
      {data / "scen/open-16-16.map.scen", "open-16-16.map.scen"},
      {data / "scen/open-16-16-random-1.scen", "open-16-16-random-1.scen"},
  };
  for (const auto& [path, name] : steps) {
    std::ofstream(path) << scen;
    const Suite suite = parse();
    ASSERT_EQ(suite.cases.size(), 1u) << path;
    EXPECT_NEAR(*suite.cases[0].octile_m, 5.5, 1e-12);
    EXPECT_NE(suite.cases[0].yaml.find("MovingAI " + name + " row 2"), std::string::npos)
        << suite.cases[0].yaml;
  }
  // The scen/ copy is the one read once it exists: a bad row there is an error in that file.
  fs::remove(data / "scen/open-16-16-random-1.scen");
  std::ofstream(data / "scen/open-16-16.map.scen") << "version 1\n2\topen-16-16.map\t16\t16";
  try {
    parse();
    ADD_FAILURE() << "read the .scen beside the map instead of the one in scen/";
  } catch (const InputError& e) {
    EXPECT_EQ(fs::path(e.file()), data / "scen/open-16-16.map.scen") << e.what();
  }
  fs::remove_all(data);
}

// A small suite that runs in well under a second per configuration.
Suite TinySuite() {
  return Parse(
      "name: tiny\n"
      "scenarios: [../scenarios/open_field.yaml]\n"
      "generators: [{type: traps, count: 1, seed: 3}]\n"
      "planners:\n  - mcsb\n  - {name: mcsb_short, type: mcsb, params: {goal_step: 0.5}}\n"
      "seeds: [1, 2]\n"
      "limits: {max_time_s: 20}\n");
}

RunTable RunTiny(const Suite& suite, int jobs, int shard_k = 1, int shard_n = 1) {
  RunnerOptions options;
  options.jobs = jobs;
  options.git_revision = "test";
  options.load = DataOptions();
  RunTable table;
  table.header = CsvColumns();
  table.rows = RunSuite(suite, PlanRuns(suite, shard_k, shard_n), options);
  return table;
}

std::size_t Column(const RunTable& table, const std::string& name) {
  const auto it = std::find(table.header.begin(), table.header.end(), name);
  EXPECT_NE(it, table.header.end()) << name;
  return static_cast<std::size_t>(it - table.header.begin());
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The CSV with the wall-clock columns blanked.
std::string WithoutWallClock(RunTable table) {
  for (std::size_t c = 0; c < table.header.size(); ++c) {
    if (!IsWallClockColumn(table.header[c])) continue;
    for (CsvRow& row : table.rows) row[c] = "";
  }
  return FormatCsv(table);
}

TEST(BenchRuns, ShardsPartitionTheRuns) {
  const Suite suite = Parse(
      "planners: all\nseeds: [1, 2, 3]\n"
      "generators: [{type: rects, count: 3}, {type: mazes, count: 2}]\n");
  const std::size_t total = suite.cases.size() * suite.planners.size() * suite.seeds.size();
  ASSERT_EQ(PlanRuns(suite).size(), total);
  for (int n : {1, 2, 3, 7}) {
    std::vector<int> seen(total, 0);
    for (int k = 1; k <= n; ++k) {
      for (const RunSpec& run : PlanRuns(suite, k, n)) {
        ASSERT_LT(run.index, total);
        ++seen[run.index];
      }
    }
    for (std::size_t i = 0; i < total; ++i) EXPECT_EQ(seen[i], 1) << "n " << n << " run " << i;
  }
  EXPECT_THROW(PlanRuns(suite, 0, 2), std::invalid_argument);
  EXPECT_THROW(PlanRuns(suite, 3, 2), std::invalid_argument);
}

TEST(BenchRuns, JobsDoNotChangeTheResultsAndMergedShardsEqualTheWhole) {
  const Suite suite = TinySuite();
  const RunTable one = RunTiny(suite, 1);
  ASSERT_EQ(one.rows.size(), 8u);
  const RunTable two = RunTiny(suite, 2);
  EXPECT_EQ(WithoutWallClock(one), WithoutWallClock(two));
  // Rows follow the run order; every run reached an outcome with a trace hash.
  const std::size_t outcome = Column(one, "outcome");
  const std::size_t reason = Column(one, "reason");
  for (std::size_t i = 0; i < one.rows.size(); ++i) {
    EXPECT_EQ(one.rows[i][0], std::to_string(i));
    EXPECT_EQ(one.rows[i][Column(one, "runs_total")], "8");
    EXPECT_NE(one.rows[i][outcome], "error") << one.rows[i][reason];
    EXPECT_EQ(one.rows[i].back().size(), 16u);
  }
  // The two seeds of a noiseless scene give the same trace; the two mcsb entries differ.
  EXPECT_EQ(one.rows[0].back(), one.rows[1].back());
  EXPECT_NE(one.rows[0].back(), one.rows[2].back());

  // Shards 1/3..3/3 written, read back and merged in a scrambled order.
  std::vector<RunTable> shards;
  std::vector<std::string> names;
  for (int k : {3, 1, 2}) {
    shards.push_back(ParseCsv(FormatCsv(RunTiny(suite, 2, k, 3)), "shard" + std::to_string(k)));
    names.push_back("shard" + std::to_string(k));
  }
  const RunTable merged = MergeTables(shards, names);
  EXPECT_EQ(WithoutWallClock(merged), WithoutWallClock(one));

  // A shard given twice, or a shard with another header, is rejected.
  std::vector<RunTable> twice = {shards[0], shards[1], shards[0]};
  EXPECT_THROW(MergeTables(twice, {"a", "b", "c"}), InputError);
  RunTable other = shards[1];
  other.header.back() = "hash";
  EXPECT_THROW(MergeTables({shards[0], other}, {"a", "b"}), InputError);
}

TEST(BenchRuns, MergeRejectsMissingShardsAndNamesTheRecordLine) {
  const Suite suite = TinySuite();
  std::vector<RunTable> shards;
  for (int k = 1; k <= 3; ++k) {
    shards.push_back(ParseCsv(FormatCsv(RunTiny(suite, 1, k, 3)), "shard" + std::to_string(k)));
  }
  // Shard 3 of 3 (runs 2 and 5) left out: not a silently partial table.
  try {
    MergeTables({shards[0], shards[1]}, {"shard1", "shard2"});
    ADD_FAILURE() << "merged two of three shards";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--merge");
    EXPECT_NE(e.message().find("2 of 8 runs are missing"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("the first is run 2"), std::string::npos) << e.what();
  }
  // Without shard 1 the first missing index is 0.
  try {
    MergeTables({shards[1], shards[2]}, {"shard2", "shard3"});
    ADD_FAILURE() << "merged two of three shards";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("3 of 8 runs are missing"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("the first is run 0"), std::string::npos) << e.what();
  }
  EXPECT_EQ(MergeTables(shards, {"1", "2", "3"}).rows.size(), 8u);

  // Shards of suites with another run count do not merge.
  RunTable bigger = shards[2];
  bigger.rows[0][Column(bigger, "runs_total")] = "9";
  EXPECT_THROW(MergeTables({shards[0], shards[1], bigger}, {"1", "2", "3"}), InputError);

  // Errors name the line a record starts on, also after a reason spanning two lines:
  // header (line 1), row 0 (lines 2-3), row 1 (line 4).
  RunTable table = shards[0];
  table.rows[0][Column(table, "reason")] = "first line\nsecond line";
  table.rows[1][Column(table, "run")] = "x";
  const RunTable read = ParseCsv(FormatCsv(table), "multi.csv");
  try {
    MergeTables({read}, {"multi.csv"});
    ADD_FAILURE() << "accepted run index 'x'";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "multi.csv");
    EXPECT_EQ(e.line(), 4) << e.what();
    EXPECT_EQ(e.field(), "run");
  }
}

TEST(BenchRuns, JobsAreCappedSoAHugeCountRunsLikeOne) {
  const Suite suite = TinySuite();
  // 8 runs: at most 8 threads start, not 100000 (which would fail to start and terminate).
  EXPECT_EQ(WithoutWallClock(RunTiny(suite, 100000)), WithoutWallClock(RunTiny(suite, 1)));
  EXPECT_EQ(RunTiny(suite, 3, 50, 100).rows.size(), 0u);  // shard 50/100 of 8 runs: empty
}

// A suite whose two planner entries sanitise to the same text ('a/b' and 'a_b').
Suite SameSanitisedNames() {
  return Parse(
      "name: dumps\nscenarios: [../scenarios/open_field.yaml]\n"
      "planners:\n  - {name: a/b, type: mcsb}\n  - {name: a_b, type: mcsb}\n"
      "seeds: [1]\nlimits: {max_time_s: 20}\n");
}

TEST(BenchRuns, DumpFilesAreOnePerRunEvenForLookAlikePlannerNames) {
  namespace fs = std::filesystem;
  const Suite suite = SameSanitisedNames();
  const fs::path dir = fs::path(::testing::TempDir()) / "bench_test_dumps";
  fs::remove_all(dir);
  RunnerOptions options;
  options.jobs = 2;
  options.dump_dir = dir.string();
  options.load = DataOptions();
  std::vector<std::string> dump_errors;
  const std::vector<RunSpec> runs = PlanRuns(suite);
  ASSERT_EQ(runs.size(), 2u);
  RunSuite(suite, runs, options, &dump_errors);
  EXPECT_TRUE(dump_errors.empty());
  std::set<std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) files.insert(entry.path().filename());
  EXPECT_EQ(files,
            (std::set<std::string>{"0__open_field__a_b__s1.yaml", "1__open_field__a_b__s1.yaml"}));
  // Each file is its own run's: the planner entries differ only by name, so compare headers.
  EXPECT_NE(ReadText(dir / "0__open_field__a_b__s1.yaml").find("x a/b x"), std::string::npos);
  EXPECT_NE(ReadText(dir / "1__open_field__a_b__s1.yaml").find("x a_b x"), std::string::npos);
  fs::remove_all(dir);
}

// Issue 14 row 8: a dump is a scenario file that loads again, whatever its name holds
// (YAML punctuation, quotes, '#'); a name with a line break is refused when loading.
TEST(BenchRuns, DumpFilesLoadBackWhateverTheScenarioIsNamed) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "bench_test_dump_names";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string name = "a: b # 'c' \"d\" [e] {f} & *g !h |i >j %k @l";
  {
    std::ofstream scenario(dir / "odd.yaml");
    YAML::Emitter out;
    out << YAML::BeginMap << YAML::Key << "name" << YAML::Value << name << YAML::EndMap;
    scenario << out.c_str() << "\ntask: {start: {x: 0, y: 0}, goal: [1, 0]}\n";
  }
  const Suite suite = Parse("scenarios: [\"" + (dir / "odd.yaml").string() +
                            "\"]\nplanners: [mcsb]\nlimits: {max_time_s: 5}\n");
  ASSERT_EQ(suite.cases.size(), 1u);
  EXPECT_EQ(suite.cases[0].name, name);
  RunnerOptions options;
  options.jobs = 1;
  options.dump_dir = (dir / "dumps").string();
  std::vector<std::string> dump_errors;
  RunSuite(suite, PlanRuns(suite), options, &dump_errors);
  EXPECT_TRUE(dump_errors.empty());
  int dumps = 0;
  for (const auto& entry : fs::directory_iterator(dir / "dumps")) {
    ++dumps;
    EXPECT_EQ(LoadScenario(entry.path().string()).name, name) << entry.path();
  }
  EXPECT_EQ(dumps, 1);

  std::ofstream(dir / "newline.yaml") << "name: \"two\\nlines\"\n"
                                      << "task: {start: {x: 0, y: 0}, goal: [1, 0]}\n";
  try {
    Parse("scenarios: [\"" + (dir / "newline.yaml").string() + "\"]\nplanners: [mcsb]\n");
    ADD_FAILURE() << "a name with a line break was accepted";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 1) << error.what();
    EXPECT_EQ(error.field(), "name") << error.what();
  }
  fs::remove_all(dir);
}

TEST(BenchRuns, DumpFailureLeavesTheRunsOutcomeAlone) {
  namespace fs = std::filesystem;
  const Suite suite = SameSanitisedNames();
  // The dump folder is a regular file: every dump write fails.
  const fs::path blocker = fs::path(::testing::TempDir()) / "bench_test_dump_blocker";
  std::ofstream(blocker) << "not a folder\n";
  RunnerOptions options;
  options.load = DataOptions();
  RunTable plain;
  plain.header = CsvColumns();
  plain.rows = RunSuite(suite, PlanRuns(suite), options);
  options.dump_dir = blocker.string();
  std::vector<std::string> dump_errors;
  RunTable dumped;
  dumped.header = CsvColumns();
  dumped.rows = RunSuite(suite, PlanRuns(suite), options, &dump_errors);
  EXPECT_EQ(WithoutWallClock(dumped), WithoutWallClock(plain));
  for (const CsvRow& row : dumped.rows) EXPECT_NE(row[Column(dumped, "outcome")], "error");
  ASSERT_EQ(dump_errors.size(), 2u);
  EXPECT_NE(dump_errors[0].find("0__open_field__a_b__s1.yaml"), std::string::npos)
      << dump_errors[0];
  EXPECT_NE(dump_errors[1].find("1__open_field__a_b__s1.yaml"), std::string::npos)
      << dump_errors[1];
  // Without a place to report them, the first failure is thrown after the runs.
  EXPECT_THROW(RunSuite(suite, PlanRuns(suite), options), std::runtime_error);
  fs::remove(blocker);
}

TEST(BenchResults, CsvRoundTripsQuotedFields) {
  RunTable table;
  table.header = {"run", "reason"};
  table.rows = {{"0", "a, \"quoted\"\nreason"}, {"1", ""}};
  const RunTable back = ParseCsv(FormatCsv(table), "t.csv");
  EXPECT_EQ(back.header, table.header);
  EXPECT_EQ(back.rows, table.rows);
  EXPECT_THROW(ParseCsv("run,reason\n0\n", "t.csv"), InputError);
  const std::vector<SkippedRow> skipped = {{"x.scen:3", "no heading, fits"}};
  const std::vector<SkippedRow> read = ParseSkippedCsv(SkippedCsv(skipped), "s.csv");
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].reason, skipped[0].reason);
}

TEST(BenchResults, SummaryCountsPlannersFamiliesAndSkippedRows) {
  RunTable table;
  table.header = CsvColumns();
  auto row = [&](const std::string& planner, const std::string& family, const std::string& outcome,
                 const std::string& ratio, const std::string& scenario = "") {
    CsvRow r(table.header.size());
    for (std::size_t c = 0; c < table.header.size(); ++c) {
      const std::string& h = table.header[c];
      if (h == "planner") r[c] = planner;
      if (h == "family") r[c] = family;
      if (h == "outcome") r[c] = outcome;
      if (h == "path_ratio") r[c] = ratio;
      if (h == "optimal_m") r[c] = "3.0";
      if (h == "scenario")
        r[c] = scenario.empty() ? planner + std::to_string(table.rows.size()) : scenario;
      if (h == "seed") r[c] = "1";
      if (h == "collisions") r[c] = outcome == "collision" ? "1" : "0";
    }
    table.rows.push_back(r);
  };
  row("a", "rects", "reached", "1.5", "r1");
  row("a", "rects", "reached", "1.1", "r2");
  row("a", "mazes", "collision", "");
  row("a", "mazes", "timeout", "");
  row("b", "rects", "reached", "2", "r1");
  row("b", "mazes", "unreachable", "");
  const std::string md = SummaryMarkdown("s", table, {{"m.scen:4", "no start heading fits"}});
  EXPECT_NE(md.find("| a | 4 | 50.0 | 25.0 | 2 | 1.300 | 1.500 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 2 | 50.0 | 0.0 | 1 | 2.000 | 2.000 |"), std::string::npos) << md;
  // b's "unreachable" had an optimum: a wrong proof, counted apart.
  EXPECT_NE(md.find("| b | 1 | 1 | 0 | 0 | 0 | 0 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| a / mazes | 2 | 0.0 | 50.0 | 0 | - | - |"), std::string::npos) << md;
  // Family matrices: success % and median ratio, one column per family, then all.
  EXPECT_NE(md.find("| a | 100.0 | 0.0 | 50.0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 100.0 | 0.0 | 50.0 |"), std::string::npos) << md;
  // Head to head: only r1 was reached by both (a: 1.5, b: 2); r2 only by a.
  EXPECT_NE(md.find("per family: rects: 1, mazes: 0."), std::string::npos) << md;
  const std::size_t head_to_head = md.find("## Head to head");
  ASSERT_NE(head_to_head, std::string::npos);
  EXPECT_NE(md.find("| a | 1.500 | - | 1.500 |", head_to_head), std::string::npos) << md;
  EXPECT_NE(md.find("| b | 2.000 | - | 2.000 |", head_to_head), std::string::npos) << md;
  EXPECT_NE(md.find("1 row(s) could not become a scenario"), std::string::npos);
  EXPECT_NE(md.find("m.scen:4: no start heading fits"), std::string::npos);
}

TEST(BenchResults, CrowdSectionSetsApartTheCasesWhereStillIsHit) {
  RunTable table;
  table.header = CsvColumns();
  auto row = [&](const std::string& planner, const std::string& scenario,
                 const std::string& outcome, const std::string& part = "") {
    CsvRow r(table.header.size());
    for (std::size_t c = 0; c < table.header.size(); ++c) {
      const std::string& h = table.header[c];
      if (h == "planner") r[c] = planner == "still" ? "wait" : planner;  // named, not typed
      if (h == "planner_type") r[c] = planner;
      if (h == "family") r[c] = "crowd";
      if (h == "scenario") r[c] = scenario;
      if (h == "seed") r[c] = "1";
      if (h == "outcome") r[c] = outcome;
      if (h == "sim_time_s") r[c] = "40";
      const bool hit = outcome == "collision";
      if (h == "collisions" || h == "collisions_moving") r[c] = hit ? "1" : "0";
      if (h == "collisions_" + part) r[c] = hit ? "1" : "0";
      if (h == "collisions_at_rest") r[c] = hit && planner == "still" ? "1" : "0";
    }
    table.rows.push_back(r);
  };
  // c1: still is hit (unavoidable at rest); c2, c3: avoidable.
  row("still", "c1", "collision", "tail");
  row("still", "c2", "timeout");
  row("still", "c3", "timeout");
  row("mcsb", "c1", "collision", "body");
  row("mcsb", "c2", "reached");
  row("mcsb", "c3", "collision", "head");
  const std::string md = SummaryMarkdown("s", table, {});
  const std::size_t section = md.find("## Crowds");
  ASSERT_NE(section, std::string::npos) << md;
  EXPECT_NE(md.find("hit in 1 of the 3 cases", section), std::string::npos) << md;
  const std::size_t avoidable = md.find("### The 2 avoidable cases", section);
  ASSERT_NE(avoidable, std::string::npos) << md;
  // All cases: mcsb 1 of 3 reached, 2 collisions (head 1, body 1).
  const std::string all_mcsb = "| mcsb | 3 | 33.3 | 66.7 | 1 | 1 | 0 | 0 | 0 | 0 | 40.0 |";
  EXPECT_LT(md.find(all_mcsb, section), avoidable) << md;
  // Avoidable: c2 reached, c3 head collision.
  EXPECT_NE(md.find("| mcsb | 2 | 50.0 | 50.0 | 1 | 0 | 0 | 0 | 0 | 0 | 40.0 |", avoidable),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| wait | 2 | 0.0 | 0.0 | 0 | 0 | 0 | 0 | 0 | 0 | - |", avoidable),
            std::string::npos)
      << md;
  // Without `still` runs there is no such section.
  table.rows.erase(table.rows.begin(), table.rows.begin() + 3);
  EXPECT_EQ(SummaryMarkdown("s", table, {}).find("## Crowds"), std::string::npos);
}

}  // namespace
}  // namespace centibug::bench
