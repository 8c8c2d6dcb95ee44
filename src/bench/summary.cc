// summary.md: per planner and per planner x family statistics over runs.csv rows, so that a
// fresh run and a merge of shards give the same summary.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "bench/summary_crowd.h"
#include "bench/summary_numbers.h"
#include "centibug/bench.h"

namespace centibug::bench {
namespace {

using internal::Median;
using internal::ParseNumber;
using internal::Percent;
using internal::Stat;

struct Group {
  int runs = 0;
  int reached = 0;
  int collided = 0;
  std::map<std::string, int> outcomes;
  int unreachable_with_path = 0;  // "unreachable" although the optimal reference found a path
  std::vector<double> ratios;     // successful runs with an optimum
  std::vector<double> tc;         // successful runs
  std::vector<double> us_per_step;
};

int Count(const Group& g, const std::string& outcome) {
  const auto it = g.outcomes.find(outcome);
  return it == g.outcomes.end() ? 0 : it->second;
}

// A difference to the first variant: signed, "-" when either side has no value.
std::string Delta(std::optional<double> value, std::optional<double> base, int digits) {
  if (!value || !base) return "-";
  double difference = *value - *base;
  // No "-0.000" for a change that rounds away.
  if (std::fabs(difference) < 0.5 * std::pow(10.0, -digits)) difference = 0.0;
  return fmt::format("{:+.{}f}", difference, digits);
}

std::optional<double> PercentValue(int part, int whole) {
  if (whole == 0) return std::nullopt;
  return 100.0 * part / whole;
}

std::optional<double> MedianValue(const std::vector<double>& v) {
  if (v.empty()) return std::nullopt;
  return Median(v);
}

// One planner x variant row: the counts, and the change against the planner's first variant
// (percentage points for the rates, runs for the wrong proofs).
std::string VariantLine(const std::string& label, const Group& g, const Group& base,
                        bool is_base) {
  auto delta = [&](std::optional<double> value, std::optional<double> first, int digits) {
    return is_base ? std::string("base") : Delta(value, first, digits);
  };
  return fmt::format(
      "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", label, g.runs,
      Percent(g.reached, g.runs),
      delta(PercentValue(g.reached, g.runs), PercentValue(base.reached, base.runs), 1),
      Percent(g.collided, g.runs),
      delta(PercentValue(g.collided, g.runs), PercentValue(base.collided, base.runs), 1),
      g.unreachable_with_path,
      delta(g.unreachable_with_path, base.unreachable_with_path, 0), Count(g, "stuck"),
      Count(g, "timeout"), Count(g, "error"), Stat(g.ratios, true, 3),
      delta(MedianValue(g.ratios), MedianValue(base.ratios), 3));
}

constexpr const char* kVariantHeader =
    "| planner / variant | runs | success % | Δ success | collision % | Δ collision | "
    "unreachable although a path exists | Δ unreachable | stuck | timeout | error | "
    "median path ratio | Δ median path ratio |\n"
    "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";

std::string StatsLine(const std::string& label, const Group& g) {
  return fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", label, g.runs,
                     Percent(g.reached, g.runs), Percent(g.collided, g.runs), g.ratios.size(),
                     Stat(g.ratios, true, 3), Stat(g.ratios, false, 3), Stat(g.tc, true, 1),
                     Stat(g.us_per_step, true, 1));
}

constexpr const char* kStatsHeader =
    "| {} | runs | success % | collision % | with optimum | median path ratio | p90 path ratio | "
    "median TC [s] | median compute [us/step] |\n"
    "|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";

/// A planner x family table of one statistic (one column per family, then "all").
std::string Matrix(const std::vector<std::string>& planners,
                   const std::vector<std::string>& families,
                   const std::map<std::string, Group>& by_planner,
                   const std::map<std::pair<std::string, std::string>, Group>& by_family,
                   const std::function<std::string(const Group&)>& cell) {
  std::string text = "| planner |";
  for (const std::string& f : families) text += " " + f + " |";
  text += " all |\n|---|";
  for (std::size_t i = 0; i <= families.size(); ++i) text += "---:|";
  text += "\n";
  for (const std::string& p : planners) {
    text += "| " + p + " |";
    for (const std::string& f : families) {
      const auto it = by_family.find({p, f});
      text += " " + (it == by_family.end() ? std::string("-") : cell(it->second)) + " |";
    }
    text += " " + cell(by_planner.at(p)) + " |\n";
  }
  return text;
}

}  // namespace

std::string SummaryMarkdown(const std::string& suite_name, const RunTable& table,
                            const std::vector<SkippedRow>& skipped) {
  auto column = [&](const char* name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < table.header.size(); ++i) {
      if (table.header[i] == name) return i;
    }
    return std::nullopt;
  };
  const auto planner = column("planner");
  const auto family = column("family");
  const auto outcome = column("outcome");
  const auto ratio = column("path_ratio");
  const auto tc = column("time_cost_tc_s");
  const auto us = column("planner_us_per_step");
  const auto collisions = column("collisions");
  const auto revision = column("git_revision");
  const auto scenario = column("scenario");
  const auto optimal = column("optimal_m");
  const auto seed = column("seed");
  const auto variant = column("variant");  // absent in runs.csv files older than the axis
  std::string text = fmt::format("# Benchmark summary: {}\n\n", suite_name);
  if (!planner || !family || !outcome) return text + "runs.csv lacks planner/family/outcome.\n";

  std::vector<std::string> planners;
  std::vector<std::string> families;
  std::map<std::string, Group> by_planner;
  std::map<std::pair<std::string, std::string>, Group> by_family;
  std::vector<std::string> revisions;
  static const std::vector<std::string> kOutcomes = {"reached",   "unreachable", "stuck",
                                                     "collision", "timeout",     "error"};
  std::vector<std::string> variants;
  std::map<std::pair<std::string, std::string>, Group> by_variant;
  // Head to head: per (scenario, variant, seed), each planner's ratio when it reached the goal.
  using RunCase = std::vector<std::string>;
  std::map<RunCase, std::map<std::string, double>> reached_ratio;
  std::map<RunCase, std::string> family_of;
  for (const CsvRow& row : table.rows) {
    const std::string& p = row[*planner];
    const std::string row_variant = variant ? row[*variant] : std::string();
    if (scenario && seed && ratio && row[*outcome] == "reached") {
      if (const auto r = ParseNumber(row[*ratio])) {
        const RunCase key = {row[*scenario], row_variant, row[*seed]};
        reached_ratio[key][p] = *r;
        family_of[key] = row[*family];
      }
    }
    if (std::find(variants.begin(), variants.end(), row_variant) == variants.end()) variants.push_back(row_variant);
    const std::string& f = row[*family];
    if (std::find(planners.begin(), planners.end(), p) == planners.end()) planners.push_back(p);
    if (std::find(families.begin(), families.end(), f) == families.end()) families.push_back(f);
    if (revision &&
        std::find(revisions.begin(), revisions.end(), row[*revision]) == revisions.end()) {
      revisions.push_back(row[*revision]);
    }
    for (Group* g : {&by_planner[p], &by_family[{p, f}], &by_variant[{p, row_variant}]}) {
      ++g->runs;
      const bool reached = row[*outcome] == "reached";
      g->reached += reached ? 1 : 0;
      const std::optional<double> hits = collisions ? ParseNumber(row[*collisions]) : std::nullopt;
      g->collided += (row[*outcome] == "collision" || (hits && *hits > 0)) ? 1 : 0;
      ++g->outcomes[row[*outcome]];
      if (row[*outcome] == "unreachable" && optimal && !row[*optimal].empty()) {
        ++g->unreachable_with_path;
      }
      if (reached && ratio) {
        if (const auto v = ParseNumber(row[*ratio])) g->ratios.push_back(*v);
      }
      if (reached && tc) {
        if (const auto v = ParseNumber(row[*tc])) g->tc.push_back(*v);
      }
      if (us) {
        if (const auto v = ParseNumber(row[*us])) g->us_per_step.push_back(*v);
      }
    }
  }
  std::string revision_text;
  for (const std::string& r : revisions) revision_text += (revision_text.empty() ? "" : ", ") + r;
  text += fmt::format(
      "{} runs, {} planners, {} families; git revision {}.\n\n"
      "Success = outcome `reached`. Path ratio = head path length / optimal reference length, "
      "over successful runs whose scenario has an optimum; TC (the paper's time cost) over "
      "successful runs; compute per step over all runs (wall clock, machine dependent).\n\n",
      table.rows.size(), planners.size(), families.size(),
      revision_text.empty() ? "unknown" : revision_text);

  text += "## Per planner\n\n" + fmt::format(kStatsHeader, "planner");
  for (const std::string& p : planners) text += StatsLine(p, by_planner[p]);

  // A path for the head's disc existed, so "unreachable" was a wrong proof (the chain follows
  // the head's path, so the disc's path is one for the whole robot up to the joint limit).
  text += "\n## Outcomes per planner\n\n| planner |";
  for (const std::string& o : kOutcomes) text += " " + o + " |";
  text += " unreachable although a path exists |\n|---|";
  for (std::size_t i = 0; i <= kOutcomes.size(); ++i) text += "---:|";
  text += "\n";
  for (const std::string& p : planners) {
    text += "| " + p + " |";
    for (const std::string& o : kOutcomes) {
      const auto it = by_planner[p].outcomes.find(o);
      text += " " + std::to_string(it == by_planner[p].outcomes.end() ? 0 : it->second) + " |";
    }
    text += " " + std::to_string(by_planner[p].unreachable_with_path) + " |\n";
  }

  text += "\n## Per planner and family\n\n" + fmt::format(kStatsHeader, "planner / family");
  for (const std::string& p : planners) {
    for (const std::string& f : families) {
      const auto it = by_family.find({p, f});
      if (it != by_family.end()) text += StatsLine(p + " / " + f, it->second);
    }
  }

  // Only with an axis: a suite without `variants:` keeps the summary it always had.
  if (variants.size() > 1) {
    text += fmt::format(
        "\n## Per planner and variant\n\nΔ = this variant minus the planner's first variant "
        "(`{}`): percentage points for success and collisions, runs for the wrong "
        "\"unreachable\", the difference of the medians for the path ratio.\n\n",
        variants.front());
    text += kVariantHeader;
    for (const std::string& p : planners) {
      const Group& base = by_variant[{p, variants.front()}];
      for (const std::string& v : variants) {
        const auto it = by_variant.find({p, v});
        if (it != by_variant.end()) {
          text += VariantLine(p + " / " + v, it->second, base, v == variants.front());
        }
      }
    }
    text += "\n## Success % by variant\n\n";
    text += Matrix(planners, variants, by_planner, by_variant,
                   [](const Group& g) { return Percent(g.reached, g.runs); });
    text += "\n## Unreachable although a path exists, by variant\n\n";
    text += Matrix(planners, variants, by_planner, by_variant,
                   [](const Group& g) { return std::to_string(g.unreachable_with_path); });
  }

  text += "\n## Success % by family\n\n";
  text += Matrix(planners, families, by_planner, by_family,
                 [](const Group& g) { return Percent(g.reached, g.runs); });
  text += "\n## Median path ratio by family (successful runs)\n\n";
  text += Matrix(planners, families, by_planner, by_family,
                 [](const Group& g) { return Stat(g.ratios, true, 3); });

  // Medians over each planner's own successes favour planners that give up on hard cases;
  // on the cases that every planner solved the comparison is like for like.
  std::map<std::string, Group> common_by_planner;
  std::map<std::pair<std::string, std::string>, Group> common_by_family;
  std::map<std::string, int> common_cases;
  for (const auto& [key, ratios] : reached_ratio) {
    if (ratios.size() != planners.size()) continue;
    const std::string& f = family_of[key];
    ++common_cases[f];
    for (const auto& [p, r] : ratios) {
      for (Group* g : {&common_by_planner[p], &common_by_family[{p, f}]}) {
        ++g->runs;
        g->ratios.push_back(r);
      }
    }
  }
  text += "\n## Head to head: median path ratio on the cases every planner reached\n\n";
  std::string counts;
  for (const std::string& f : families) {
    const auto it = common_cases.find(f);
    counts += fmt::format("{}{}: {}", counts.empty() ? "" : ", ", f,
                          it == common_cases.end() ? 0 : it->second);
  }
  text += std::string(variants.size() > 1 ? "Cases (scenario, variant and seed)"
                                          : "Cases (scenario and seed)") +
          " every planner reached, per family: " + counts + ".\n\n";
  if (!common_by_planner.empty()) {
    text += Matrix(planners, families, common_by_planner, common_by_family,
                   [](const Group& g) { return Stat(g.ratios, true, 3); });
  }

  text += internal::CrowdSection(table);

  text += fmt::format("\n## Skipped MovingAI rows\n\n{} row(s) could not become a scenario",
                      skipped.size());
  if (skipped.empty()) return text + ".\n";
  text += " (also in skipped.csv):\n\n";
  const std::size_t shown = std::min<std::size_t>(skipped.size(), 200);
  for (std::size_t i = 0; i < shown; ++i) {
    text += "- " + skipped[i].source + ": " + skipped[i].reason + "\n";
  }
  if (shown < skipped.size()) text += fmt::format("- ... and {} more\n", skipped.size() - shown);
  return text;
}

}  // namespace centibug::bench
