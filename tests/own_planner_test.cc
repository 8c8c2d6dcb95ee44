// The tutorial's own planner (examples/own-planner, docs/tutorial-own-planner.md): registered
// from outside the library, it is found by name by scenarios, MakePlanner and bench suites,
// and judged like a built-in one.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "../examples/own-planner/straight_planner.h"
#include "centibug/bench.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"
#include "scene_runner.h"

namespace centibug {
namespace {

Outcome RunStraight(const std::string& scene) {
  return centibug_test::RunScene(scene, "my_straight").trace.outcome;
}

TEST(OwnPlanner, RegisteredFromOutsideItRunsByName) {
  own_planner::RegisterStraightPlanner();
  ASSERT_NE(FindPlanner("my_straight"), nullptr);
  const std::vector<std::string> users = UserPlannerNames();
  EXPECT_NE(std::find(users.begin(), users.end(), "my_straight"), users.end());
  EXPECT_EQ(RunStraight("open_field"), Outcome::kReached);
  EXPECT_EQ(RunStraight("long_wall"), Outcome::kCollision);  // it sees nothing
  // A scenario file may name it like any planner.
  const ScenarioDef named = ParseScenario(
      "task: {start: {x: 0, y: 0}, goal: [1, 0]}\nplanner: {type: my_straight, "
      "params: {aim_tolerance: 0.01}}\n",
      "t.yaml", ".");
  EXPECT_EQ(named.planner.params.at("aim_tolerance"), 0.01);
  EXPECT_THROW(RegisterPlanner(*FindPlanner("mcsb")), std::invalid_argument);
}

TEST(OwnPlanner, BenchedAgainstMcsb) {
  own_planner::RegisterStraightPlanner();
  const bench::Suite suite = bench::ParseSuite(
      "name: own\nplanners: [my_straight, mcsb]\n"
      "scenarios: [../scenarios/open_field.yaml, ../scenarios/long_wall.yaml]\n",
      "own.yaml", centibug_test::ScenariosDir() + "../suites");
  const std::vector<bench::CsvRow> rows =
      bench::RunSuite(suite, bench::PlanRuns(suite), bench::RunnerOptions{});
  const auto& columns = bench::CsvColumns();
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), name) -
                                    columns.begin());
  };
  int straight_reached = 0;
  int mcsb_reached = 0;
  for (const bench::CsvRow& row : rows) {
    const bool reached = row[column("outcome")] == "reached";
    (row[column("planner")] == "my_straight" ? straight_reached : mcsb_reached) += reached;
  }
  EXPECT_EQ(straight_reached, 1);  // open_field only
  EXPECT_EQ(mcsb_reached, 2);
}

}  // namespace
}  // namespace centibug
