#include "bench/summary_crowd.h"

#include "bench/summary_numbers.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace centibug::bench::internal {
namespace {

struct CrowdGroup {
  int runs = 0;
  int reached = 0;
  int collided = 0;  // runs with a collision
  int head = 0, body = 0, tail = 0, at_rest = 0, self = 0, stat = 0;
  std::vector<double> time;           // sim time of successful runs [s]
  std::vector<double> discomfort;     // share of time within 0.2 m of a moving obstacle
  std::vector<double> min_moving;     // closest approach to a moving obstacle [m]
  std::vector<double> still_approach; // time standing while one came closer [s]
};

constexpr const char* kHeader =
    "| planner | runs | success % | collision % | head | body | tail | at rest | static | "
    "self | median time to goal [s] | median discomfort | median closest [m] | "
    "median still while approached [s] |\n"
    "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";

std::string Line(const std::string& planner, const CrowdGroup& g) {
  return fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
                     planner, g.runs, Percent(g.reached, g.runs), Percent(g.collided, g.runs),
                     g.head, g.body, g.tail, g.at_rest, g.stat, g.self, Stat(g.time, true, 1),
                     Stat(g.discomfort, true, 3), Stat(g.min_moving, true, 3),
                     Stat(g.still_approach, true, 1));
}

}  // namespace

std::string CrowdSection(const RunTable& table) {
  std::map<std::string, std::size_t> at;
  for (std::size_t i = 0; i < table.header.size(); ++i) at[table.header[i]] = i;
  for (const char* needed : {"planner", "scenario", "seed", "outcome", "collisions"}) {
    if (at.count(needed) == 0) return "";
  }
  auto cell = [&](const CsvRow& row, const char* name) -> std::string {
    const auto it = at.find(name);
    return it == at.end() ? std::string() : row[it->second];
  };
  auto count = [&](const CsvRow& row, const char* name) {
    return static_cast<int>(ParseNumber(cell(row, name)).value_or(0.0));
  };
  using RunCase = std::vector<std::string>;  // scenario, variant, seed
  auto key = [&](const CsvRow& row) {
    return RunCase{cell(row, "scenario"), cell(row, "variant"), cell(row, "seed")};
  };
  std::set<RunCase> still_cases;
  std::set<RunCase> unavoidable;
  for (const CsvRow& row : table.rows) {
    // By type, so a suite entry {name: wait, type: still} counts too.
    const std::string type = at.count("planner_type") != 0 ? cell(row, "planner_type")
                                                           : cell(row, "planner");
    if (type != "still") continue;
    still_cases.insert(key(row));
    if (cell(row, "outcome") == "collision" || count(row, "collisions") > 0) {
      unavoidable.insert(key(row));
    }
  }
  if (still_cases.empty()) return "";

  std::vector<std::string> planners;
  std::map<std::string, CrowdGroup> all;
  std::map<std::string, CrowdGroup> avoidable;
  for (const CsvRow& row : table.rows) {
    if (still_cases.count(key(row)) == 0) continue;  // a case `still` did not run
    const std::string& planner = cell(row, "planner");
    if (std::find(planners.begin(), planners.end(), planner) == planners.end()) {
      planners.push_back(planner);
    }
    std::vector<CrowdGroup*> groups = {&all[planner]};
    if (unavoidable.count(key(row)) == 0) groups.push_back(&avoidable[planner]);
    for (CrowdGroup* g : groups) {
      ++g->runs;
      const bool reached = cell(row, "outcome") == "reached";
      g->reached += reached ? 1 : 0;
      const int hits = count(row, "collisions");
      g->collided += (cell(row, "outcome") == "collision" || hits > 0) ? 1 : 0;
      g->head += count(row, "collisions_head");
      g->body += count(row, "collisions_body");
      g->tail += count(row, "collisions_tail");
      g->at_rest += count(row, "collisions_at_rest");
      g->self += count(row, "collisions_self");
      g->stat += hits - count(row, "collisions_moving") - count(row, "collisions_self");
      if (reached) {
        if (const auto v = ParseNumber(cell(row, "sim_time_s"))) g->time.push_back(*v);
      }
      if (const auto v = ParseNumber(cell(row, "discomfort"))) g->discomfort.push_back(*v);
      if (const auto v = ParseNumber(cell(row, "min_clearance_moving_m"))) {
        g->min_moving.push_back(*v);
      }
      if (const auto v = ParseNumber(cell(row, "still_while_approached_s"))) {
        g->still_approach.push_back(*v);
      }
    }
  }
  std::string text = fmt::format(
      "\n## Crowds: all cases and the avoidable ones\n\n"
      "`still` (never moves) was hit in {} of the {} cases it ran: there the moving obstacles "
      "walk into a robot that waits where it starts (unavoidable at rest). Collisions are "
      "counted by part (head / body / tail: the rake that was hit), with the head not driving "
      "(at rest), with static obstacles and with the own body. Discomfort = share of the run "
      "with a moving obstacle within 0.2 m; closest = least clearance to a moving obstacle; "
      "still while approached = time standing while one within 1 m came closer.\n\n"
      "### All {} cases\n\n{}",
      unavoidable.size(), still_cases.size(), still_cases.size(), kHeader);
  for (const std::string& p : planners) text += Line(p, all[p]);
  text += fmt::format("\n### The {} avoidable cases (`still` not hit)\n\n{}",
                      still_cases.size() - unavoidable.size(), kHeader);
  for (const std::string& p : planners) text += Line(p, avoidable[p]);
  return text;
}

}  // namespace centibug::bench::internal
